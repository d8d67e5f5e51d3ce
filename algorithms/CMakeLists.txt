# Swarm algorithm modules: each a library (include/ src/ test/) plus a main.
