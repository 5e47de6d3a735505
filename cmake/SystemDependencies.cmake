# Every system dependency, checked at configure time with the Debian package that provides
# it, so a machine that lacks one fails here in one line per miss (naming the package and
# scripts/install-deps.sh) instead of 80 steps into the build. The list here and the one in
# scripts/install-deps.sh are kept in step by tests/packaging/check_packages.sh.
include(CheckIncludeFiles)

set(CELVK_MISSING_PACKAGES "")

# celvk_missing(WHAT PACKAGE): records a miss and prints its line.
function(celvk_missing what package)
  message(NOTICE "celvk: ${what} not found: install the Debian package ${package} "
                 "(scripts/install-deps.sh installs every dependency)")
  set(CELVK_MISSING_PACKAGES ${CELVK_MISSING_PACKAGES} ${package} PARENT_SCOPE)
endfunction()

# celvk_require_package(PACKAGE NAME [find_package arguments...]): find_package, quietly.
macro(celvk_require_package package name)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    celvk_missing("CMake package ${name}" ${package})
  endif()
endmacro()

# celvk_require_program(PACKAGE VARIABLE PROGRAM): find_program into VARIABLE.
macro(celvk_require_program package variable program)
  find_program(${variable} ${program})
  if(NOT ${variable})
    celvk_missing("program ${program}" ${package})
  endif()
endmacro()

# celvk_require_header(PACKAGE HEADER [PREREQUISITE...]): a header the sources include from
# the system, after the headers it needs first (X11's extension headers need Xlib.h).
macro(celvk_require_header package header)
  string(MAKE_C_IDENTIFIER "CELVK_HAVE_${header}" have)
  check_include_files("${ARGN};${header}" ${have} LANGUAGE CXX)
  if(NOT ${have})
    unset(${have} CACHE)  # look again on the next configure, after the install
    celvk_missing("header <${header}>" ${package})
  endif()
endmacro()

# celvk_require_file(PACKAGE VARIABLE NAME PATHS...): a data file (a Vulkan manifest).
macro(celvk_require_file package variable name)
  find_file(${variable} ${name} PATHS ${ARGN} NO_DEFAULT_PATH)
  if(NOT ${variable})
    celvk_missing("${name}" ${package})
  endif()
endmacro()

# Call after the last check: one fatal line when anything was missing.
function(celvk_check_dependencies)
  if(CELVK_MISSING_PACKAGES)
    list(REMOVE_DUPLICATES CELVK_MISSING_PACKAGES)
    list(JOIN CELVK_MISSING_PACKAGES " " packages)
    message(FATAL_ERROR "celvk: missing Debian packages: ${packages}; run scripts/install-deps.sh")
  endif()
endfunction()
