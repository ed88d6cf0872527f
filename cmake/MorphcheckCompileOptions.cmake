# Project-wide warning and sanitizer flags, applied through one interface
# target that every morphcheck library and executable links.
add_library(morphcheck_options INTERFACE)
add_library(morphcheck::options ALIAS morphcheck_options)
target_compile_options(morphcheck_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(MORPHCHECK_WARNINGS_AS_ERRORS)
  target_compile_options(morphcheck_options INTERFACE -Werror)
endif()
if(MORPHCHECK_SANITIZE)
  target_compile_options(morphcheck_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(morphcheck_options INTERFACE -fsanitize=address,undefined)
endif()
