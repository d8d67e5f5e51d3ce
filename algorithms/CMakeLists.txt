# Swarm algorithm modules: each a library (include/ src/ test/) plus a main.
add_subdirectory(common)
add_subdirectory(heartbeat)
