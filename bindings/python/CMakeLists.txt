# The compiled half of the `clearance` package: clearance/_core*.so.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "FreeCAD's interpreter")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE})
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(_core module.cpp)
target_link_libraries(_core PRIVATE clearance_brep)
clearance_install_module(_core)
