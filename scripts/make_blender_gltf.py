# Makes the Blender-exported test files in tests/data/blender/ (run: blender -b --python this.py).
# A small scene as a Blender user builds one: a bevelled cube, a UV sphere, Suzanne, a 12-gon
# cylinder (n-gon caps) and a cone parented to a turned, unevenly scaled empty (its world matrix
# shears), each with a coloured material; exported by Blender 3.4's own glTF 2.0 exporter as .glb and
# as embedded .gltf, and by its OBJ exporter as the reference (same axes: +Y up, -Z forward).
import math
import os
import bpy

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "blender")
os.makedirs(out, exist_ok=True)
bpy.ops.wm.read_factory_settings(use_empty=True)


def material(name, rgb):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    m.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (*rgb, 1.0)
    return m


def finish(obj, name, rgb):
    obj.name = name
    obj.data.name = name + "Mesh"
    obj.data.materials.append(material(name + "Material", rgb))
    return obj


bpy.ops.mesh.primitive_cube_add(size=0.08, location=(0.0, 0.0, 0.04))
cube = finish(bpy.context.object, "BevelledCube", (0.8, 0.3, 0.2))
bpy.ops.object.modifier_add(type="BEVEL")
cube.modifiers["Bevel"].width = 0.008
cube.modifiers["Bevel"].segments = 2
bpy.ops.object.modifier_apply(modifier="Bevel")

bpy.ops.mesh.primitive_uv_sphere_add(segments=16, ring_count=8, radius=0.035, location=(0.12, 0.02, 0.035))
finish(bpy.context.object, "Sphere", (0.2, 0.5, 0.8))

bpy.ops.mesh.primitive_monkey_add(size=0.07, location=(-0.12, 0.0, 0.05), rotation=(0.0, 0.0, math.radians(30)))
finish(bpy.context.object, "Suzanne", (0.9, 0.8, 0.3))

bpy.ops.mesh.primitive_cylinder_add(vertices=12, radius=0.03, depth=0.06, end_fill_type="NGON",
                                    location=(0.0, 0.12, 0.03), rotation=(math.radians(90), 0.0, 0.0))
finish(bpy.context.object, "Cylinder", (0.3, 0.8, 0.4))

bpy.ops.object.empty_add(location=(0.0, -0.12, 0.03), rotation=(0.0, 0.0, math.radians(45)))
parent = bpy.context.object
parent.name = "TurnedEmpty"
parent.scale = (2.0, 1.0, 1.0)
bpy.ops.mesh.primitive_cone_add(vertices=10, radius1=0.02, depth=0.04, location=(0.0, -0.12, 0.03),
                                rotation=(0.0, math.radians(30), 0.0))
cone = finish(bpy.context.object, "Cone", (0.7, 0.4, 0.9))
cone.parent = parent
cone.matrix_parent_inverse = parent.matrix_world.inverted()
bpy.context.view_layer.update()

bpy.ops.export_scene.gltf(filepath=os.path.join(out, "scene.glb"), export_format="GLB", export_yup=True)
bpy.ops.export_scene.gltf(filepath=os.path.join(out, "scene.gltf"), export_format="GLTF_EMBEDDED", export_yup=True)
bpy.ops.export_scene.obj(filepath=os.path.join(out, "scene.obj"), use_materials=False, use_uvs=False,
                         use_normals=False, use_triangles=False, axis_forward="-Z", axis_up="Y")
