# Blender's cloth modifier on the hanging-cloth scene of clothsim's default:
# a 1 m x 1 m sheet of N x N vertices in the x-z plane, its two top corners
# pinned, default cloth settings at quality 5 (Blender's default), simulated
# for one second (frames 1..25 at 24 fps). Run headless:
#   blender -b --factory-startup -t THREADS --python blender_hanging_cloth.py -- N [SECONDS]
# Prints one JSON line: vertices, frames, simulated_s, wall_s.
import json
import sys
import time

import bpy

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
n = int(args[0]) if args else 65
seconds = float(args[1]) if len(args) > 1 else 1.0

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
fps = scene.render.fps / scene.render.fps_base
frames = int(round(seconds * fps))
scene.frame_start = 1
scene.frame_end = 1 + frames

# N x N vertices (N - 1 subdivisions in Blender 3.4), 1 m across, turned upright into the x-z plane.
bpy.ops.mesh.primitive_grid_add(x_subdivisions=n - 1, y_subdivisions=n - 1, size=1.0, rotation=(1.5707963267948966, 0, 0))
sheet = bpy.context.active_object
mesh = sheet.data
if len(mesh.vertices) != n * n:
    raise SystemExit("expected %d vertices, got %d" % (n * n, len(mesh.vertices)))

# The two top corners (largest z, smallest and largest x) pinned.
world = [sheet.matrix_world @ v.co for v in mesh.vertices]
top = max(p.z for p in world)
corners = [i for i, p in enumerate(world) if abs(p.z - top) < 1e-6 and abs(abs(p.x) - 0.5) < 1e-6]
pin = sheet.vertex_groups.new(name="pin")
pin.add(corners, 1.0, "REPLACE")

cloth = sheet.modifiers.new(name="Cloth", type="CLOTH")
cloth.settings.quality = 5
cloth.settings.vertex_group_mass = "pin"
cloth.point_cache.frame_start = scene.frame_start
cloth.point_cache.frame_end = scene.frame_end

start = time.perf_counter()
for frame in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(frame)
wall = time.perf_counter() - start

depsgraph = bpy.context.evaluated_depsgraph_get()
evaluated = sheet.evaluated_get(depsgraph)
lowest = min((evaluated.matrix_world @ v.co).z for v in evaluated.data.vertices)
print(json.dumps({"peer": "blender", "version": bpy.app.version_string, "vertices": n * n,
                  "pinned": len(corners), "quality": cloth.settings.quality, "frames": frames,
                  "simulated_s": frames / fps, "wall_s": round(wall, 3), "min_z_m": round(lowest, 4)}))
