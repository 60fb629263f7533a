target_sources(uno PRIVATE camera.cpp pinhole_model.cpp radtan_model.cpp kannala_brandt_model.cpp)
