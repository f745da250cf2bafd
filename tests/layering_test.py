#!/usr/bin/env python3
"""The include arrows of the tree point one way (README.md, "Layout").

Every #include of every source and header under controllers/, engine/ and app/ is read and
checked against the layer order: a layer includes only the layers before it. Also: the
controllers package (the algorithm a robot's own software links) includes nothing but the
standard library, Eigen and itself; app/ sees no Bullet header. Exits 1 naming each arrow that
points the wrong way.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)

# glissade/LAYER/... headers, lowest first
ENGINE_ORDER = ["kinematics", "controllers", "io", "geometry", "scan", "scene", "sim"]
# app/ folders and the app folders each may include (besides glissade/* and itself)
APP_ALLOWED = {
    "analysis": {"record"},
    "record": set(),
    "input": set(),
    "output": set(),
    "render": {"output"},
    "study": {"record"},
    "stress": set(),
    "gui": {"input", "output", "render"},
    "study_gui": {"gui", "input", "output", "render", "record", "study"},
    "cli": {"analysis", "gui", "input", "output", "record", "render", "stress", "study",
            "study_gui"},
}
BULLET = re.compile(r"^(btBullet|BulletCollision|BulletDynamics|LinearMath|HACD)")


def layer_of(path):
    rel = path.relative_to(ROOT).parts
    if rel[0] == "controllers":
        return "kinematics" if rel[1] == "kinematics" else "controllers"
    if rel[0] == "engine":
        return rel[1]
    return None


def check(path, problems):
    text = path.read_text(encoding="utf-8")
    rel = path.relative_to(ROOT)
    for kind, target in INCLUDE.findall(text):
        close = ">" if kind == "<" else '"'
        where = f"{rel}: #include {kind}{target}{close}"
        if rel.parts[0] in ("controllers", "engine"):
            layer = layer_of(path)
            if kind == "<":
                if layer in ("kinematics", "controllers") and "/" in target and not target.startswith("Eigen/"):
                    problems.append(f"{where}: the controllers package includes only the standard library and Eigen")
                continue
            m = re.match(r"glissade/(\w+)/", target)
            if m is None:
                continue  # a private header of the same layer (its own src/)
            if m.group(1) not in ENGINE_ORDER:
                problems.append(f"{where}: engine and controllers include no app header")
            elif ENGINE_ORDER.index(m.group(1)) > ENGINE_ORDER.index(layer):
                problems.append(f"{where}: {layer} is below {m.group(1)}")
        else:  # app/
            folder = rel.parts[1] if len(rel.parts) > 2 else None
            if kind == "<":
                if BULLET.match(target):
                    problems.append(f"{where}: app/ sees no Bullet header")
                continue
            if target == "glissade/geometry/bullet_shapes.h":
                problems.append(f"{where}: app/ sees no Bullet header")
            m = re.match(r"(\w+)/", target)
            if m is None or m.group(1) == "glissade" or m.group(1) == folder:
                continue
            if folder not in APP_ALLOWED:
                problems.append(f"{where}: app/{folder}/ is not a known layer (tests/layering_test.py)")
            elif m.group(1) not in APP_ALLOWED[folder]:
                problems.append(f"{where}: app/{folder}/ may include {sorted(APP_ALLOWED[folder]) or 'no other app folder'}")


def main():
    problems = []
    files = 0
    for top in ("controllers", "engine", "app"):
        for path in sorted((ROOT / top).rglob("*")):
            if path.suffix in (".h", ".cc") and path.is_file():
                files += 1
                check(path, problems)
    for p in problems:
        print(p)
    print(f"{files} files, {len(problems)} arrows pointing the wrong way")
    if files < 100:
        print("expected the whole tree (over 100 sources and headers)")
        return 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
