# Script mode: writes IN as a C++ raw string literal function NS::NAME() into OUT.
file(READ ${IN} _text)
string(FIND "${_text}" ")ssl_embed\"" _clash)
if(NOT _clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter used for embedding")
endif()
file(WRITE ${OUT}.tmp "#include <string_view>\nnamespace ${NS} {\nstd::string_view ${NAME}() {\n  static constexpr std::string_view kText = R\"ssl_embed(${_text})ssl_embed\";\n  return kText;\n}\n}  // namespace ${NS}\n")
file(RENAME ${OUT}.tmp ${OUT})
