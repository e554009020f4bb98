add_library(shipnav_warnings INTERFACE)
target_compile_options(shipnav_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
  $<$<BOOL:${SHIPNAV_WERROR}>:-Werror>
  # NOTE: with ASan instrumentation GCC 12 reports -Wmaybe-uninitialized inside copies of
  # std::variant<..., std::map> (the config Value), a false positive of its flow analysis; it stays a warning
  # there instead of failing the -Werror sanitizer build. The Release build keeps it an error.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<BOOL:${SHIPNAV_SANITIZE}>>:-Wno-error=maybe-uninitialized>)

add_library(shipnav_sanitizers INTERFACE)
if(SHIPNAV_SANITIZE AND CMAKE_BUILD_TYPE STREQUAL "RelWithDebInfo")
  # ASan + UBSan instrumentation of Eigen-heavy code with full debug info is what makes the sanitizer build slow:
  # filters/error_state_ekf_15.cpp took 415 s at -O2 -g and 147 s at -O1 -g1 here (on a loaded 2-core machine).
  # -g1 keeps the line tables the sanitizer reports need; -O1 is what the ASan documentation recommends.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
endif()
if(SHIPNAV_SANITIZE)
  target_compile_options(shipnav_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(shipnav_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
