# Writes OUT: `const char* const NAME` holding the text of IN (a file built into the binary).
file(READ "${IN}" text)
file(WRITE "${OUT}.tmp" "// Generated from ${IN} by cmake/embed_text.cmake.\nnamespace footing {\nextern const char* const ${NAME};\nconst char* const ${NAME} = R\"footing_text(${text})footing_text\";\n}  // namespace footing\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
