#!/usr/bin/env python3
"""Mutates the gallery's curve networks (assets/sketch/: strokes dropped, cut, doubled or jittered)
and surfaces each with `airclay surface`: every case must either give a surface or a one-line error
with exit status 1, never a crash or a hang. Prints one line a case and the count of bad ones.
Run from the repository root after a build: python3 scripts/fuzz_sketch.py [SEED] [CASES]"""
import glob
import json
import os
import random
import subprocess
import sys
import tempfile


def mutate(doc, rng):
    strokes = doc.get("strokes", [])
    mode = rng.choice(["drop", "jitter", "dup", "cut"])
    if mode == "drop" and strokes:
        for _ in range(rng.randint(1, 3)):
            if strokes:
                strokes.pop(rng.randrange(len(strokes)))
    elif mode == "jitter":
        sigma = 3.0 * rng.random()
        for stroke in strokes:
            for p in stroke["points"]:
                for k in range(3):
                    p[k] += rng.gauss(0, sigma)
    elif mode == "dup" and strokes:
        strokes.append(json.loads(json.dumps(rng.choice(strokes))))
    elif mode == "cut" and strokes:
        stroke = rng.choice(strokes)
        n = len(stroke["points"])
        if n > 6:
            a = rng.randrange(n // 2)
            stroke["points"] = stroke["points"][a:a + n // 2]
    doc["strokes"] = strokes
    return mode


def main():
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    cases = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    airclay = os.environ.get("AIRCLAY", "build/bin/airclay")
    rng = random.Random(seed)
    assets = sorted(glob.glob("assets/sketch/*.json"))
    bad = 0
    with tempfile.TemporaryDirectory() as folder:
        for case in range(cases):
            source = rng.choice(assets)
            doc = json.load(open(source))
            mode = mutate(doc, rng)
            path = os.path.join(folder, "case%d.json" % case)
            json.dump(doc, open(path, "w"))
            name = "%d %s %s" % (case, os.path.basename(source), mode)
            try:
                run = subprocess.run([airclay, "surface", path, "-o", os.path.join(folder, "out.obj"), "--json", "--levels", "2"],
                                     capture_output=True, text=True, timeout=60)
            except subprocess.TimeoutExpired:
                print("HANG", name)
                bad += 1
                continue
            errors = run.stderr.strip().splitlines()
            if run.returncode not in (0, 1) or (run.returncode == 1 and len(errors) != 1):
                print("BAD", name, run.returncode, errors[-3:])
                bad += 1
            elif run.returncode == 0:
                result = json.loads(run.stdout)
                print("ok", name, result["network"]["faces"], "faces", "closed" if result["closed"] else "open",
                      "self-crossing" if result["self_intersecting"] else "")
            else:
                print("refused", name, errors[0][:120])
    print("bad", bad)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
