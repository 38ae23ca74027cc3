# cmake -DIN=page.html -DOUT=page.cpp -P embed_page.cmake
# Turns the replay page template into a C++ source defining kReplayPage, so the template stays
# an ordinary HTML file to edit and the forehand binary needs no file beside it.
file(READ "${IN}" text)
string(FIND "${text}" ")FHPAGE\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )FHPAGE\"")
endif()
file(WRITE "${OUT}.tmp"
  "// Generated from tools/replay/replay_page.html by embed_page.cmake; edit the template, not this.\n"
  "#include \"tools/replay/replay_page.hpp\"\n"
  "namespace forehand::replay {\n"
  "const char* const kReplayPage = R\"FHPAGE(${text})FHPAGE\";\n"
  "}  // namespace forehand::replay\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
file(REMOVE "${OUT}.tmp")
