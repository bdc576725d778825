#!/usr/bin/env python3
"""Synthesises the recorded hand sessions the replay tests use (device mm, 60 frames a second), against
assets/default_scene.json, whose cube's bounding box holds the device point (-120, 230, 10).

grab_move_release.jsonl: point into the cube, space (capture), make a fist, move the palm by
(+50, +20, 0) over 1 s, space (release), move away another +30 in x (the cube must not follow).
grab_hand_lost.jsonl: the same, but the hand vanishes halfway through the move (at t = 1.3 s).
rotate_yaw.jsonl: capture, then four open fingers turned 30 degrees to the left for 1 s, release.
scale_circle.jsonl: capture, then the pointing finger draws a clockwise 30 mm circle, release.
scale_axial.jsonl: the same circle with two fingers pointing along +x."""
import json

RATE = 60

def hand(palm, tip, fist, extended=None, direction=(0, 0, -1)):
    fingers = []
    for k, name in enumerate(["thumb", "index", "middle", "ring", "pinky"]):
        if name == "index":
            t = tip
        else:
            t = [palm[0] + 10 * k - 20, palm[1] - 12, palm[2] - 25]
        ext = extended[k] if extended is not None else (name == "index") and not fist
        fingers.append({"type": name, "tip": [round(v, 4) for v in t], "direction": list(direction), "extended": ext})
    return {"id": 3, "side": "right",
            "palm": {"position": [round(v, 4) for v in palm], "normal": [0, -1, 0], "direction": list(direction)},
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

def operate(kind):
    """Point into the cube, capture at 0.6 s, operate from 0.8 s to 1.8 s, release at 2.0 s."""
    import math
    frames = []
    inside = [-120.0, 230.0, 10.0]
    offset = [15.0, 15.0, 75.0]
    for i in range(int(2.3 * RATE) + 1):
        t = i / RATE
        tip = list(inside)
        extended = [False, True, False, False, False]
        direction = (0, 0, -1)
        if t < 0.5:
            u = t / 0.5
            tip = [-60 + (inside[0] + 60) * u, 250 + (inside[1] - 250) * u, 80 + (inside[2] - 80) * u]
        elif t >= 0.8:
            u = min(1.0, (t - 0.8) / 1.0)  # the tip stays where the circle ended: no jump
            if kind == "rotate" and t < 1.8:
                extended = [False, True, True, True, True]
                a = math.radians(30)
                direction = (round(-math.sin(a), 6), 0, round(-math.cos(a), 6))
            else:
                if kind == "axial":
                    extended = [False, True, True, False, False]
                    direction = (1, 0, 0)
                if kind == "axial":
                    # Around the fingers' axis (+x), clockwise looking along the fingers.
                    a = 2 * math.pi * 1.1 * u
                    tip = [inside[0], inside[1] + 30 * math.cos(a) - 30, inside[2] + 30 * math.sin(a)]
                else:
                    a = -2 * math.pi * 1.1 * u  # clockwise as the user, looking at the screen, sees it
                    tip = [inside[0] + 30 * math.cos(a) - 30, inside[1] + 30 * math.sin(a), inside[2]]
        palm = [tip[j] + offset[j] for j in range(3)]
        keys = ["space"] if (abs(t - 0.6) < 0.5 / RATE or abs(t - 2.0) < 0.5 / RATE) else []
        frames.append({"t": round(t, 6), "hands": [hand(palm, tip, False, extended, direction)], "keys": keys})
    return frames

outputs = [("grab_move_release.jsonl", session(None)), ("grab_hand_lost.jsonl", session(1.3)),
           ("rotate_yaw.jsonl", operate("rotate")), ("scale_circle.jsonl", operate("uniform")),
           ("scale_axial.jsonl", operate("axial"))]
for name, frames in outputs:
    with open(name, "w") as out:
        for f in frames:
            out.write(json.dumps(f) + "\n")
