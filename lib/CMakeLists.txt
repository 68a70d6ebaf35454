add_subdirectory(rheology)
add_subdirectory(io)
add_subdirectory(plot)

add_subdirectory(collapse)
add_subdirectory(axisym)
add_subdirectory(foam)
