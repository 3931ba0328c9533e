# SPDX-License-Identifier: GPL-3.0-or-later
# Do flowrep's OBJ outputs open whole in Blender? (ctest blender_import)
#
#   python3 test/blender_import_test.py --flowrep build/tools/flowrep --mesh data/vase.obj --work DIR
#
# Runs flowrep on MESH, then Blender in the background (`blender -b --python` this
# same file) with Blender's own OBJ importers (the default `wm.obj_import` and, when
# present, the legacy `import_scene.obj`), and checks what they imported against the
# files: network.obj gives one object per curve and every vertex and `l` segment;
# regions.obj gives every vertex and face, and one material per `newmtl` of
# regions.mtl with its `Kd` colour. Exit code 77 (ctest SKIP_RETURN_CODE) when
# `blender` is not installed; non-zero on any mismatch.
import os
import shutil
import subprocess
import sys

SKIP = 77


def obj_counts(path):
    """Vertices, 2-vertex `l` segments, faces, objects and `usemtl` names of an OBJ file."""
    v = segments = faces = 0
    objects, materials, long_lines = [], set(), 0
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t:
                continue
            if t[0] == "v":
                v += 1
            elif t[0] == "l":
                segments += len(t) - 2
                long_lines += len(t) > 3
            elif t[0] == "f":
                faces += 1
            elif t[0] == "o":
                objects.append(t[1])
            elif t[0] == "usemtl":
                materials.add(t[1])
    return {"v": v, "segments": segments, "faces": faces, "objects": objects, "usemtl": materials,
            "long_lines": long_lines}


def mtl_colours(path):
    """newmtl name -> Kd (r, g, b) of an MTL file."""
    out, name = {}, None
    with open(path) as f:
        for line in f:
            t = line.split()
            if t and t[0] == "newmtl":
                name = t[1]
                out[name] = None
            elif t and t[0] == "Kd" and name is not None:
                out[name] = tuple(float(x) for x in t[1:4])
    return out


def inside_blender(work):
    import bpy  # noqa: F401  (only inside Blender)

    failures = []

    def check(what, got, want):
        print("%-58s %s (file: %s)" % (what, got, want))
        if got != want:
            failures.append("%s: Blender imported %s, the file has %s" % (what, got, want))

    def fresh_scene():
        bpy.ops.wm.read_factory_settings(use_empty=True)

    def imported_meshes():
        return [o for o in bpy.context.scene.objects if o.type == "MESH"]

    importers = [("wm.obj_import", lambda p: bpy.ops.wm.obj_import(filepath=p))]
    if hasattr(bpy.ops.import_scene, "obj"):
        importers.append(("import_scene.obj (legacy)", lambda p: bpy.ops.import_scene.obj(filepath=p)))

    network = os.path.join(work, "network.obj")
    regions = os.path.join(work, "regions.obj")
    n = obj_counts(network)
    r = obj_counts(regions)
    colours = mtl_colours(os.path.join(work, "regions.mtl"))
    if n["long_lines"]:
        failures.append("network.obj has %d `l` lines with more than 2 vertices" % n["long_lines"])
    for name, run in importers:
        fresh_scene()
        run(network)
        meshes = imported_meshes()
        check(name + " network.obj objects", len(meshes), len(n["objects"]))
        check(name + " network.obj vertices", sum(len(o.data.vertices) for o in meshes), n["v"])
        check(name + " network.obj edges", sum(len(o.data.edges) for o in meshes), n["segments"])

        fresh_scene()
        run(regions)
        meshes = imported_meshes()
        check(name + " regions.obj vertices", sum(len(o.data.vertices) for o in meshes), r["v"])
        check(name + " regions.obj faces", sum(len(o.data.polygons) for o in meshes), r["faces"])
        used = {s.material.name for o in meshes for s in o.material_slots if s.material}
        check(name + " regions.obj materials", len(used), len(colours))
        # Every face's material is a region material with the colour regions.mtl gives it.
        wrong = 0
        for o in meshes:
            for s in o.material_slots:
                m = s.material
                want = colours.get(m.name.split(".")[0]) if m else None
                got = tuple(m.diffuse_color[:3]) if m else None
                if m and m.use_nodes and m.node_tree and "Principled BSDF" in m.node_tree.nodes:
                    got = tuple(m.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value[:3])
                if want is None or got is None or max(abs(a - b) for a, b in zip(got, want)) > 1e-3:
                    wrong += 1
        check(name + " regions.obj materials with a wrong colour", wrong, 0)
    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        sys.exit(1)
    print("PASS: Blender imported every curve segment, every region face and every region colour")


def driver(argv):
    import argparse

    ap = argparse.ArgumentParser()
    ap.add_argument("--flowrep", required=True)
    ap.add_argument("--mesh", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--blender", default="blender")
    a = ap.parse_args(argv)
    blender = shutil.which(a.blender)
    if not blender:
        print("blender is not installed: test skipped (Debian: apt-get install blender)")
        return SKIP
    shutil.rmtree(a.work, ignore_errors=True)
    subprocess.run([a.flowrep, a.mesh, "-o", a.work, "-q"], check=True)
    for f in ("network.obj", "regions.obj", "regions.mtl"):
        if not os.path.isfile(os.path.join(a.work, f)):
            print("FAILED: flowrep wrote no " + f)
            return 1
    env = dict(os.environ, FLOWREP_BLENDER_WORK=os.path.abspath(a.work))
    return subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1",
                           "--python", os.path.abspath(__file__)], env=env).returncode


if __name__ == "__main__":
    try:
        import bpy  # noqa: F401
        in_blender = True
    except ImportError:
        in_blender = False
    if in_blender:
        inside_blender(os.environ["FLOWREP_BLENDER_WORK"])
    else:
        sys.exit(driver(sys.argv[1:]))
