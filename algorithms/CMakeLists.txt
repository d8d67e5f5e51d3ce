# Swarm algorithm modules: each a library (include/ src/ test/) plus a main.
add_subdirectory(common)
# geometry: points, random streams and segment distances shared by the planners.
add_subdirectory(geometry)
add_subdirectory(formation)
add_subdirectory(assignment)
add_subdirectory(takeoff)
add_subdirectory(heartbeat)
add_subdirectory(landing)
add_subdirectory(muscop)
# terrain: terrain following (thesis §7.2), used by the MUSCOP agents.
add_subdirectory(terrain)
add_subdirectory(reconfig)
