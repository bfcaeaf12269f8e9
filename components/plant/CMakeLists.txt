# The plant node; the plant itself is the library in sim/ (Eigen and the standard library).
swiftlet_component(plant TARGET swiftlet_plant SOURCES plant_node.cpp LIBS swiftlet_sim)
