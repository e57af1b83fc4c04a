# Warning flags for project targets only (never for third-party headers, which are SYSTEM).
function(boilcht_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(BOILCHT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
