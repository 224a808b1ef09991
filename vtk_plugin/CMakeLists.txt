# The VTK interactor-style plugin, the viewer and the scenario runner (docs/vtk.md).
# Depends on idl/, dds/, record/, scenes/ and VTK; never on detection code.
add_subdirectory(input)
