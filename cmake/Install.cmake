# Where the addon's files go, twice:
# - component `addon`: a FreeCAD Mod folder (the prefix), as tools/lib.sh installs
#   it into ~/.local/share/FreeCAD/Mod/Clearance;
# - component `deb`: the freecad-clearance Debian package (cpack): the same Mod
#   folder in FreeCAD's system Mod directory, /usr/share/freecad/Mod/Clearance,
#   `import clearance` for /usr/bin/python3 through a .pth file, and
#   clearance-check in /usr/bin.
set(CLEARANCE_SYSTEM_MOD share/freecad/Mod/Clearance)

function(clearance_install_mod_files)
  foreach(pair "addon;." "deb;${CLEARANCE_SYSTEM_MOD}")
    list(GET pair 0 component)
    list(GET pair 1 root)
    install(FILES Init.py InitGui.py TestClearance.py package.xml LICENSE DESTINATION ${root} COMPONENT ${component})
    install(FILES tests/python/test_api.py tests/python/__init__.py DESTINATION ${root}/clearance_tests COMPONENT ${component})
    install(DIRECTORY tests/data DESTINATION ${root}/clearance_tests COMPONENT ${component})
    install(DIRECTORY Resources DESTINATION ${root} COMPONENT ${component})
    install(DIRECTORY workbench/ DESTINATION ${root}/clearance COMPONENT ${component} PATTERN "__pycache__" EXCLUDE)
  endforeach()
endfunction()

# The compiled module, next to the Python package.
function(clearance_install_module target)
  install(TARGETS ${target} LIBRARY DESTINATION clearance COMPONENT addon)
  install(TARGETS ${target} LIBRARY DESTINATION ${CLEARANCE_SYSTEM_MOD}/clearance COMPONENT deb)
endfunction()

clearance_install_mod_files()

set(PACKAGE_FILES ${CMAKE_BINARY_DIR}/package)
file(WRITE ${PACKAGE_FILES}/clearance-check
     "#!/bin/sh\n# The headless clearance check of the freecad-clearance package.\nexec /usr/bin/python3 -m clearance.cli \"$@\"\n")
file(WRITE ${PACKAGE_FILES}/clearance.pth "/usr/${CLEARANCE_SYSTEM_MOD}\n")
install(PROGRAMS ${PACKAGE_FILES}/clearance-check DESTINATION bin COMPONENT deb)
install(FILES ${PACKAGE_FILES}/clearance.pth DESTINATION lib/python3/dist-packages COMPONENT deb)

set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL deb)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_NAME freecad-clearance)
set(CPACK_DEBIAN_PACKAGE_NAME freecad-clearance)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "Clearance developers <clearance@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Certified clearance between NURBS faces and solids, a FreeCAD workbench")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Certified minimum distance and clearance between trimmed NURBS faces and solids:
a FreeCAD workbench (point to face, face and solid clearance, assembly analysis,
live clearance objects), the Python module `clearance` and the headless
clearance-check command for STEP, IGES, BREP and FCStd files.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.org/clearance")
# dpkg-shlibdeps adds the libraries the module links (OCCT, TBB, the OpenCL loader).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The module is built for one Python (3.11 on Debian 12, 3.13 on Debian 13): the package
# says which, from the interpreter found at configure time.
if(Python3_FOUND)
  math(EXPR CLEARANCE_PYTHON_NEXT "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "freecad-python3 (>= 0.20), python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${CLEARANCE_PYTHON_NEXT})")
endif()
# PoCL runs the OpenCL kernels on the CPU (without it: the C++ thread backend);
# matplotlib draws the report's pictures.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "pocl-opencl-icd, python3-matplotlib")
# Removal takes the bytecode Python left beside the modules with it (cmake/deb/prerm).
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/cmake/deb/prerm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/package)  # its scratch files too, wherever cpack runs
set(CPACK_OUTPUT_FILE_PREFIX ${CMAKE_BINARY_DIR}/package)
include(CPack)
