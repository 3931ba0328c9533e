# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DREADME=README.md -DEXAMPLE=examples/one_call_example.cpp -P check_readme_example.cmake
# Fails unless README's first ```cpp block is EXAMPLE from its first #include on,
# so that the README shows the program the ctest example_one_call runs.
file(READ "${README}" readme)
file(READ "${EXAMPLE}" example)
string(FIND "${readme}" "```cpp\n" start)
if(start EQUAL -1)
  message(FATAL_ERROR "${README}: no ```cpp block")
endif()
math(EXPR start "${start} + 7")
string(SUBSTRING "${readme}" ${start} -1 block)
string(FIND "${block}" "```" end)
string(SUBSTRING "${block}" 0 ${end} block)
string(FIND "${example}" "#include" first)
string(SUBSTRING "${example}" ${first} -1 code)
if(NOT block STREQUAL code)
  message(FATAL_ERROR "README's ```cpp block differs from ${EXAMPLE} (from its first #include on): "
                      "copy the file into the README")
endif()
message(STATUS "README's C++ example is ${EXAMPLE}")
