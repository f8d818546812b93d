# Turns a text file into a C++ source defining
#   std::string_view vakhum::detail::${SYMBOL}();
# Usage: cmake -DINPUT=file -DOUTPUT=file.cpp -DSYMBOL=name -P embed_text.cmake
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR byte_count "${hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
string(REGEX REPLACE "(('\\\\x[0-9a-f][0-9a-f]',){32})" "\\1\n" bytes "${bytes}")
file(WRITE "${OUTPUT}.tmp"
"// Generated from ${INPUT} by cmake/embed_text.cmake. Do not edit.
#include <string_view>
namespace vakhum::detail {
static const char ${SYMBOL}_bytes[] = {
${bytes}
};
std::string_view ${SYMBOL}() { return {${SYMBOL}_bytes, ${byte_count}}; }
}  // namespace vakhum::detail
")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
