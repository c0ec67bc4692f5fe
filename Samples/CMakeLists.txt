# Samples: the glTF sample scene host.
add_subdirectory(SceneHost)
