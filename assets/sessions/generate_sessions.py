#!/usr/bin/env python3
"""Synthesises the recorded hand sessions the replay tests use (device mm, 60 frames a second), against
assets/default_scene.json, whose cube's bounding box holds the device point (-120, 230, 10).

grab_move_release.jsonl: point into the cube, space (capture), make a fist, move the palm by
(+50, +20, 0) over 1 s, space (release), move away another +30 in x (the cube must not follow).
grab_hand_lost.jsonl: the same, but the hand vanishes halfway through the move (at t = 1.3 s)."""
import json

RATE = 60

def hand(palm, tip, fist):
    fingers = []
    for k, name in enumerate(["thumb", "index", "middle", "ring", "pinky"]):
        if name == "index":
            t = tip
        else:
            t = [palm[0] + 10 * k - 20, palm[1] - 12, palm[2] - 25]
        fingers.append({"type": name, "tip": [round(v, 4) for v in t], "direction": [0, 0, -1],
                        "extended": (name == "index") and not fist})
    return {"id": 3, "side": "right",
            "palm": {"position": [round(v, 4) for v in palm], "normal": [0, -1, 0], "direction": [0, 0, -1]},
            "fingers": fingers}

def session(lost_at=None):
    frames = []
    inside = [-120.0, 230.0, 10.0]
    offset = [15.0, 15.0, 75.0]  # palm relative to the index tip
    for i in range(int(2.6 * RATE) + 1):
        t = i / RATE
        keys = []
        if t < 0.5:
            u = t / 0.5
            tip = [-60 + (inside[0] + 60) * u, 250 + (inside[1] - 250) * u, 80 + (inside[2] - 80) * u]
            palm = [tip[j] + offset[j] for j in range(3)]
            fist = False
        else:
            base = [inside[j] + offset[j] for j in range(3)]
            if t < 0.8:
                move = 0.0
            elif t < 1.8:
                move = (t - 0.8) / 1.0
            else:
                move = 1.0
            extra = 30.0 * min(1.0, max(0.0, (t - 2.1) / 0.4))
            palm = [base[0] + 50 * move + extra, base[1] + 20 * move, base[2]]
            tip = [palm[0] - offset[0], palm[1] - offset[1], palm[2] - offset[2]]
            fist = 0.65 <= t < 2.05
        if abs(t - 0.6) < 0.5 / RATE or abs(t - 2.0) < 0.5 / RATE:
            keys = ["space"]
        hands = [] if (lost_at is not None and t >= lost_at) else [hand(palm, tip, fist)]
        frames.append({"t": round(t, 6), "hands": hands, "keys": keys})
    return frames

for name, lost in [("grab_move_release.jsonl", None), ("grab_hand_lost.jsonl", 1.3)]:
    with open(name, "w") as out:
        for f in session(lost):
            out.write(json.dumps(f) + "\n")
