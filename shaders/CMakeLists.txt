airclay_add_shaders(airclay_shaders
  mesh.vert
  mesh.frag
  line.vert
  line.frag)
