# Renders one Godot shader the way brdf-render renders its BRDF, in the real
# engine: the same UV sphere (64 x 32, brdf-render's vertices, normals and
# tangents), the camera at (0, 0, 3.2) looking at the origin with a 45 degree
# vertical field of view, one omni light at (2.5, 3, 4) of energy 1 with no
# falloff (omni_attenuation 0), a black background; then saves the frame.
# With --material, the material is a .tres resource (brdf-emit --emit=material)
# in the project, loaded as Godot loads one; the script prints each shader
# parameter the material holds, for godot-check.py to compare with the
# reflection's defaults.
# usage: godot3 --path DIR -s render.gd --resolution WxH -- (--shader FILE | --material NAME) --out PNG
# (--material NAME loads res://NAME.tres: an argument ending in .tres would be
# taken for a scene to run)
extends SceneTree

var frames = 0
var out_path = ""

func _init():
	var shader_path = ""
	var material_path = ""
	var args = OS.get_cmdline_args()
	for i in range(args.size() - 1):
		if args[i] == "--shader":
			shader_path = args[i + 1]
		elif args[i] == "--material":
			material_path = args[i + 1]
		elif args[i] == "--out":
			out_path = args[i + 1]
	var material = null
	if material_path != "":
		material = ResourceLoader.load("res://" + material_path + ".tres")
		if not (material is ShaderMaterial):
			printerr("render.gd: ", material_path, " is not a ShaderMaterial resource")
			quit(2)
			return
		for p in VisualServer.shader_get_param_list(material.shader.get_rid()):
			print("render.gd: shader_param ", p["name"], " = ", material.get_shader_param(p["name"]))
	else:
		var file = File.new()
		if shader_path == "" or out_path == "" or file.open(shader_path, File.READ) != OK:
			printerr("render.gd: give --shader FILE (readable) or --material NAME (res://NAME.tres), and --out PNG")
			quit(2)
			return
		var shader = Shader.new()
		shader.code = file.get_as_text()
		file.close()
		material = ShaderMaterial.new()
		material.shader = shader

	var scene = Spatial.new()
	var mesh = MeshInstance.new()
	mesh.mesh = sphere(64, 32)
	mesh.material_override = material
	scene.add_child(mesh)
	var camera = Camera.new()
	camera.translation = Vector3(0, 0, 3.2)
	camera.fov = 45
	camera.near = 0.1
	camera.far = 100
	scene.add_child(camera)
	var light = OmniLight.new()
	light.translation = Vector3(2.5, 3.0, 4.0)
	light.light_energy = 1.0
	light.omni_range = 1000.0
	light.omni_attenuation = 0.0
	scene.add_child(light)
	VisualServer.set_default_clear_color(Color(0, 0, 0))
	get_root().add_child(scene)
	camera.make_current()

# brdf-render's makeSphere (lib/Render/Mesh.cpp), vertex for vertex and
# triangle for triangle.
func sphere(slices, stacks):
	var positions = PoolVector3Array()
	var normals = PoolVector3Array()
	var tangents = PoolRealArray()
	var indices = PoolIntArray()
	for j in range(stacks + 1):
		var theta = PI * j / stacks
		for i in range(slices + 1):
			var phi = 2 * PI * i / slices
			var p = Vector3(sin(theta) * cos(phi), cos(theta), sin(theta) * sin(phi))
			positions.append(p)
			normals.append(p)
			tangents.append_array([-sin(phi), 0.0, cos(phi), 1.0])
	for j in range(stacks):
		for i in range(slices):
			var a = j * (slices + 1) + i
			var b = a + slices + 1
			indices.append_array([a, b, a + 1, a + 1, b, b + 1])
	var arrays = []
	arrays.resize(Mesh.ARRAY_MAX)
	arrays[Mesh.ARRAY_VERTEX] = positions
	arrays[Mesh.ARRAY_NORMAL] = normals
	arrays[Mesh.ARRAY_TANGENT] = tangents
	arrays[Mesh.ARRAY_INDEX] = indices
	var result = ArrayMesh.new()
	result.add_surface_from_arrays(Mesh.PRIMITIVE_TRIANGLES, arrays)
	return result

func _idle(_delta):
	frames += 1
	# A few frames: the shader compiles on first use.
	if frames == 4:
		var image = get_root().get_texture().get_data()
		image.flip_y()
		var status = image.save_png(out_path)
		print("render.gd: saved ", out_path, " (", image.get_width(), "x", image.get_height(), ")" if status == OK else "")
		quit(0 if status == OK else 1)
