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
if(SHIPNAV_SANITIZE)
  target_compile_options(shipnav_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(shipnav_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
