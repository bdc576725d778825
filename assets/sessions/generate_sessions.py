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


# Sessions for the other tools, against assets/local_scene.json (a 50 mm quad ball resting on the
# origin, its top at scene y = 100; the 60 mm cube at x = -120; the camera looks along -z, so a device
# point (x, y, z) is the scene point (x, y - 200, z)).
# navigate_fly.jsonl: F2, a pointing finger moves 60 mm right, then turns 20 degrees left, then a fist.
# navigate_zoom.jsonl: F2, an open hand rises 100 mm, then a fist.
# select_plane_cut.jsonl: F3, the open hand palm up inside the cube at y = 40, Enter, then K (cut out).
# select_sphere_split.jsonl: F4, a clockwise 30 mm circle grows the sphere, Enter held on the ball's top
#   while moving 10 mm right, then D (split off).
# patch_move.jsonl: F3 with the palm up at the ball's centre height, Enter (the upper half), F5, a fist
#   lifts 30 mm, then the open hand ends the move.
# sculpt.jsonl: F6, the fingertip sphere (20 mm) comes down to 10 mm above the ball's top, goes back up.
# extrude.jsonl: F7, the sphere sunk 5 mm into the ball's top rises by 30 mm, then a fist.

FINGERS = ["thumb", "index", "middle", "ring", "pinky"]

def tool_hand(tip, extended, direction=(0, 0, -1), normal=(0, -1, 0), palm=None):
    """A right hand whose index tip is at tip; curled fingers sit under the palm."""
    if palm is None:
        palm = [tip[0] + 15, tip[1] + 15, tip[2] + 75]
    fingers = []
    for k, name in enumerate(FINGERS):
        if name == "index":
            t = tip
        elif extended[k]:
            t = [tip[0] + 12 * (k - 1), tip[1], tip[2] + 5 * k]
        else:
            t = [palm[0] + 10 * k - 20, palm[1] - 12, palm[2] - 25]
        fingers.append({"type": name, "tip": [round(c, 4) for c in t], "direction": [round(c, 6) for c in direction],
                        "extended": extended[k]})
    return {"id": 3, "side": "right",
            "palm": {"position": [round(c, 4) for c in palm], "normal": list(normal),
                     "direction": [round(c, 6) for c in direction]},
            "fingers": fingers}

POINT = [False, True, False, False, False]
FIST = [False] * 5
OPEN = [True] * 5

def frames_for(duration, make):
    out = []
    for i in range(int(round(duration * RATE)) + 1):
        t = i / RATE
        hands, keys = make(t)
        out.append({"t": round(t, 6), "hands": hands, "keys": keys})
    return out

def at(t, when):
    return abs(t - when) < 0.5 / RATE

def ramp(t, t0, t1):
    return min(1.0, max(0.0, (t - t0) / (t1 - t0)))

def navigate_fly(t):
    import math
    a = math.radians(20) * ramp(t, 1.2, 1.7)
    direction = (-math.sin(a), 0, -math.cos(a))
    tip = [60 * ramp(t, 0.2, 1.2), 250, 100]
    keys = ["f2"] if at(t, 0) else []
    return [tool_hand(tip, FIST if t >= 1.75 else POINT, direction)], keys

def navigate_zoom(t):
    palm = [0, 250 + 100 * ramp(t, 0.2, 1.2), 80]
    tip = [palm[0] - 15, palm[1] - 15, palm[2] - 75]
    keys = ["f2"] if at(t, 0) else []
    return [tool_hand(tip, FIST if t >= 1.25 else OPEN, palm=palm)], keys

def select_plane_cut(t):
    palm = [-120, 240, 10]
    tip = [palm[0], palm[1], palm[2] - 60]
    keys = ["f3"] if at(t, 0) else ["enter"] if at(t, 0.4) else ["k"] if at(t, 0.7) else []
    return [tool_hand(tip, OPEN, normal=(0, 1, 0), palm=palm)], keys

def select_sphere_split(t):
    import math
    if t < 1.2:
        u = ramp(t, 0.2, 1.2)
        a = -2 * math.pi * 1.1 * u  # clockwise as the user sees it, looking along the finger (-z)
        tip = [30 * math.cos(a) - 30, 420 + 30 * math.sin(a), 100]
    else:
        u = ramp(t, 1.2, 1.5)
        start = [30 * math.cos(-2 * math.pi * 1.1) - 30, 420 + 30 * math.sin(-2 * math.pi * 1.1), 100]
        end = [10 * ramp(t, 1.5, 1.8), 300, 0]
        tip = [start[k] + (end[k] - start[k]) * u for k in range(3)] if t < 1.5 else end
    keys = ["f4"] if at(t, 0) else ["enter"] if 1.5 <= t <= 1.8 else ["d"] if at(t, 2.0) else []
    return [tool_hand(tip, POINT)], keys

def patch_move(t):
    lift = 30 * ramp(t, 0.8, 1.8)
    palm = [0, 250 + lift, 0]
    tip = [palm[0], palm[1], palm[2] - 60]
    keys = ["f3"] if at(t, 0) else ["enter"] if at(t, 0.3) else ["f5"] if at(t, 0.5) else []
    shape = OPEN if t < 0.5 or t >= 2.0 else FIST
    return [tool_hand(tip, shape, normal=(0, 1, 0), palm=palm)], keys

def sculpt(t):
    y = 340 - 30 * ramp(t, 0.3, 0.8) + 50 * ramp(t, 1.0, 1.3)
    keys = ["f6"] if at(t, 0) else []
    return [tool_hand([0, y, 0], POINT)], keys

def extrude(t):
    y = 295 + 30 * ramp(t, 0.3, 0.8)
    keys = ["f7"] if at(t, 0) else []
    return [tool_hand([0, y, 0], FIST if t >= 0.9 else POINT)], keys

for name, duration, make in [("navigate_fly.jsonl", 1.9, navigate_fly), ("navigate_zoom.jsonl", 1.4, navigate_zoom),
                             ("select_plane_cut.jsonl", 0.9, select_plane_cut),
                             ("select_sphere_split.jsonl", 2.2, select_sphere_split),
                             ("patch_move.jsonl", 2.2, patch_move), ("sculpt.jsonl", 1.8, sculpt),
                             ("extrude.jsonl", 1.1, extrude)]:
    with open(name, "w") as out:
        for f in frames_for(duration, make):
            out.write(json.dumps(f) + "\n")

# deform_ball.jsonl (against assets/local_scene.json): F3 with the palm down at y = 20, Enter (the
# vertices below), F10, R (the fixed region); F3 with the palm up at y = 80, Enter (the top cap), F10,
# Enter (the handle); a fist moves 40 mm right from 0.9 s to 1.9 s; the open hand at 2.1 s commits.
def deform_ball(t):
    keys = (["f3"] if at(t, 0) else ["enter"] if at(t, 0.2) else ["f10"] if at(t, 0.3) else ["r"] if at(t, 0.35)
            else ["f3"] if at(t, 0.45) else ["enter"] if at(t, 0.6) else ["f10"] if at(t, 0.7)
            else ["enter"] if at(t, 0.75) else [])
    if t < 0.45:
        palm = [0, 220, 0]
        return [tool_hand([0, 220, -60], OPEN, normal=(0, -1, 0), palm=palm)], keys
    if t < 0.85 or t >= 2.1:
        palm = [40 if t >= 2.1 else 0, 280, 0]
        return [tool_hand([palm[0], 280, -60], OPEN, normal=(0, 1, 0), palm=palm)], keys
    palm = [40 * ramp(t, 0.9, 1.9), 280, 0]
    return [tool_hand([palm[0], 280, -60], FIST, normal=(0, 1, 0), palm=palm)], keys

with open("deform_ball.jsonl", "w") as out:
    for f in frames_for(2.4, deform_ball):
        out.write(json.dumps(f) + "\n")

# align.jsonl (against assets/default_scene.json): point into the cube, space captures at 0.6 s, the
# open hand tilted 20 degrees about z (rolled right) from 0.8 s, "a" aligns at 1.0 s, space releases
# at 1.3 s: the cube turns so the hand's plane is its horizontal.
def align(t):
    import math
    inside = [-120.0, 230.0, 10.0]
    if t < 0.5:
        u = t / 0.5
        tip = [-60 + (inside[0] + 60) * u, 250 + (inside[1] - 250) * u, 80 + (inside[2] - 80) * u]
    else:
        tip = inside
    a = math.radians(20) if t >= 0.8 else 0.0
    normal = (round(math.sin(a), 9), round(-math.cos(a), 9), 0)
    shape = OPEN if t >= 0.8 else POINT
    keys = ["space"] if at(t, 0.6) or at(t, 1.3) else ["a"] if at(t, 1.0) else []
    return [tool_hand(tip, shape, normal=normal)], keys

with open("align.jsonl", "w") as out:
    for f in frames_for(1.5, align):
        out.write(json.dumps(f) + "\n")
