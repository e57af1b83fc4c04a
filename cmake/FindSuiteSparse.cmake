# SuiteSparse 5.12 (Debian libsuitesparse-dev) ships no CMake config; this module defines
# imported targets SuiteSparse::<component> for the components asked for, with their helpers:
#   klu     -> amd, colamd, btf, suitesparseconfig
#   cholmod -> amd, colamd, camd, ccolamd, suitesparseconfig
#   umfpack -> amd, cholmod, suitesparseconfig
find_path(SuiteSparse_INCLUDE_DIR NAMES SuiteSparse_config.h PATH_SUFFIXES suitesparse)

set(_ss_helpers suitesparseconfig amd colamd camd ccolamd btf)
set(_ss_deps_klu amd colamd btf suitesparseconfig)
set(_ss_deps_cholmod amd colamd camd ccolamd suitesparseconfig)
set(_ss_deps_umfpack amd cholmod suitesparseconfig)

foreach(_lib IN LISTS _ss_helpers SuiteSparse_FIND_COMPONENTS)
  if(NOT TARGET SuiteSparse::${_lib})
    find_library(SuiteSparse_${_lib}_LIBRARY NAMES ${_lib})
    if(SuiteSparse_${_lib}_LIBRARY AND SuiteSparse_INCLUDE_DIR)
      add_library(SuiteSparse::${_lib} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${_lib} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_${_lib}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
      set(SuiteSparse_${_lib}_FOUND TRUE)
    endif()
  endif()
endforeach()

foreach(_comp IN LISTS SuiteSparse_FIND_COMPONENTS)
  if(TARGET SuiteSparse::${_comp} AND DEFINED _ss_deps_${_comp})
    foreach(_dep IN LISTS _ss_deps_${_comp})
      if(TARGET SuiteSparse::${_dep})
        set_property(TARGET SuiteSparse::${_comp} APPEND PROPERTY INTERFACE_LINK_LIBRARIES SuiteSparse::${_dep})
      endif()
    endforeach()
  endif()
endforeach()

# SUNDIALS' own config refers to SUNDIALS::KLU; point it at these targets so one KLU is linked.
if(TARGET SuiteSparse::klu AND NOT TARGET SUNDIALS::KLU)
  add_library(SUNDIALS::KLU INTERFACE IMPORTED)
  target_link_libraries(SUNDIALS::KLU INTERFACE SuiteSparse::klu)
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS SuiteSparse_INCLUDE_DIR
  HANDLE_COMPONENTS)
