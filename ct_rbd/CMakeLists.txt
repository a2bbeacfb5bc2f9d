find_package(urdfdom REQUIRED CONFIG)

ct_add_module(rbd
  src/GeneratedDynamics.cpp
  src/Instantiations.cpp
  src/UrdfParser.cpp)
# urdfdom stays an implementation detail: no ct_rbd header includes it.
target_link_libraries(ct_rbd PUBLIC ct_optcon PRIVATE urdfdom::urdfdom_model)
