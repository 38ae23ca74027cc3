# cmake -DOUT=lcm_schema_texts.cpp -DFILES="a.lcm;b.lcm" -P embed_schemas.cmake
# The project's message definitions as C++ strings, so the log tools decode exactly the types the
# apps were built with and need no file beside the binary.
set(body "")
foreach(f ${FILES})
  file(READ "${f}" text)
  string(FIND "${text}" ")FHLCM\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${f} contains the raw-string delimiter )FHLCM\"")
  endif()
  get_filename_component(name "${f}" NAME)
  string(APPEND body "    {\"${name}\", R\"FHLCM(${text})FHLCM\"},\n")
endforeach()
file(WRITE "${OUT}.tmp"
  "// Generated from lcmtypes/*.lcm by tools/log/embed_schemas.cmake; edit the .lcm files, not this.\n"
  "#include \"tools/log/lcm_schema_texts.hpp\"\n"
  "namespace forehand::logtools {\n"
  "const std::vector<SchemaText>& schema_texts() {\n"
  "  static const std::vector<SchemaText> texts{\n${body}  };\n"
  "  return texts;\n"
  "}\n"
  "}  // namespace forehand::logtools\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
file(REMOVE "${OUT}.tmp")
