# bench: see the component's README section in docs/.
add_subdirectory(netsim)
