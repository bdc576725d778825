#!/usr/bin/env python3
"""Writes reach_cube.jsonl: a right hand (device space, mm) pointing and moving its index fingertip from
above the middle of the default scene into the cube's capture sphere, 3 s at 30 Hz. The default camera
has yaw 0, so a device point (x, y, z) is the scene point (x, y - 200, z)."""
import json, math

start = (40.0, 160.0, 140.0)   # scene mm, outside every capture sphere
end = (-120.0, 35.0, 10.0)     # scene mm, inside the cube's (centre (-120, 30, 10), radius 52)

def ease(u):
    return 0.5 - 0.5 * math.cos(math.pi * u)

with open("reach_cube.jsonl", "w") as out:
    for i in range(91):
        t = i / 30.0
        u = ease(t / 3.0)
        tip = [s + (e - s) * u for s, e in zip(start, end)]
        dev = lambda p: [round(p[0], 3), round(p[1] + 200.0, 3), round(p[2], 3)]
        palm = [tip[0] + 10, tip[1] + 15, tip[2] + 75]
        curled = lambda dx: [palm[0] + dx, palm[1] - 12, palm[2] - 25]
        frame = {
            "t": round(t, 4),
            "hands": [{
                "id": 1, "side": "right",
                "palm": {"position": dev(palm), "stabilized": dev(palm), "normal": [0, -1, 0], "direction": [0, 0, -1]},
                "fingers": [
                    {"type": "thumb", "tip": dev([palm[0] - 35, palm[1] - 5, palm[2] - 30]), "direction": [-0.6, 0, -0.8], "extended": False},
                    {"type": "index", "tip": dev(tip), "direction": [0, 0, -1], "extended": True},
                    {"type": "middle", "tip": dev(curled(-5)), "direction": [0, -1, 0], "extended": False},
                    {"type": "ring", "tip": dev(curled(10)), "direction": [0, -1, 0], "extended": False},
                    {"type": "pinky", "tip": dev(curled(25)), "direction": [0, -1, 0], "extended": False},
                ],
            }],
            "keys": [],
        }
        out.write(json.dumps(frame) + "\n")
