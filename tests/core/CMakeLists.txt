# One test executable per core area, each listed in its own folder.
add_subdirectory(model)
add_subdirectory(dynamics)
add_subdirectory(bvp)
add_subdirectory(io)
add_subdirectory(ocp)
add_subdirectory(shooting)
add_subdirectory(sim)
add_subdirectory(direct)
