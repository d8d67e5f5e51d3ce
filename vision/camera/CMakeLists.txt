# camera: see vision/CMakeLists.txt
