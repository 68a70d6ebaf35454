# `cmake --install`'s part for the Python package (run at install time, with the install
# prefix): the package granvisc, with libgranvisc_c.so beside its modules, goes where the
# prefix's python3 finds it - the python3 of the prefix (a virtual environment, or a Python
# installed there), else the python3 found at configure time, asked for the directory of its
# search path under the prefix (Debian's /usr/local/lib/python3.X/dist-packages for /usr/local).
# A prefix no python3 searches gets the package in <prefix>/lib/python3.X/site-packages, and
# the install says which PYTHONPATH makes it found.
# Variables: GRANVISC_PYTHON_PACKAGE (the build tree's package folder), GRANVISC_PYTHON3.
set(prefix "${CMAKE_INSTALL_PREFIX}")
set(python "${GRANVISC_PYTHON3}")
if(EXISTS "${prefix}/bin/python3")
  set(python "${prefix}/bin/python3")
endif()
if(NOT python)
  message(WARNING "granvisc: no python3 to install the Python package for; it is in ${GRANVISC_PYTHON_PACKAGE}")
  return()
endif()
set(where [=[
import os, sys, sysconfig
prefix = os.path.realpath(sys.argv[-1])
found = [p for p in sys.path if p.endswith(("site-packages", "dist-packages"))
         and os.path.realpath(p).startswith(prefix + os.sep)]
print((found[0] if found else sysconfig.get_path("purelib", "posix_prefix", vars={"base": prefix})) +
      ("" if found else "\n(not searched)"), end="")
]=])
execute_process(COMMAND "${python}" -c "${where}" "${prefix}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "granvisc: ${python} could not say where Python packages go under ${prefix}")
endif()
string(REPLACE "\n(not searched)" "" dir "${out}")
file(INSTALL "${GRANVISC_PYTHON_PACKAGE}" DESTINATION "${dir}" USE_SOURCE_PERMISSIONS
     PATTERN "__pycache__" EXCLUDE)
if(NOT dir STREQUAL out)
  message(STATUS "granvisc: ${python} does not search ${dir}: PYTHONPATH=${dir} python3 finds granvisc")
endif()
