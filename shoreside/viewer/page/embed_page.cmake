# cmake -DIN=fleet_page.html -DOUT=fleet_page_template.cpp -P embed_page.cmake
# Turns the page template into a C++ source defining kFleetPageTemplate, so the template stays
# an ordinary HTML file to edit and no binary needs a file beside it.
file(READ "${IN}" text)
string(FIND "${text}" ")FHPAGE\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )FHPAGE\"")
endif()
file(WRITE "${OUT}.tmp"
  "// Generated from shoreside/viewer/page/fleet_page.html by embed_page.cmake; edit the template, not this.\n"
  "namespace forehand::shoreside {\n"
  "extern const char* const kFleetPageTemplate;\n"
  "const char* const kFleetPageTemplate = R\"FHPAGE(${text})FHPAGE\";\n"
  "}  // namespace forehand::shoreside\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
file(REMOVE "${OUT}.tmp")
