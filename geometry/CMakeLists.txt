# Shapes and seeding. CGAL (issue 3) will be confined to one 2D and one 3D .cpp here.
add_library(fibresph_geometry STATIC shapes.cpp seeding.cpp)
target_link_libraries(fibresph_geometry PUBLIC fibresph_sim)
