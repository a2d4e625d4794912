# Writes OUTPUT, a C++ source defining uavsim::sim::viewerBundle() with the bytes of INPUT
# (the 3D viewer's JavaScript), so the program needs no file beside it at run time.
file(READ ${INPUT} hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR size "${hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
# One line every 32 bytes keeps the file readable for compilers and people.
string(REGEX REPLACE "((0x[0-9a-f][0-9a-f],){32})" "\\1\n" bytes "${bytes}")
file(WRITE ${OUTPUT}
  "// Generated from ${INPUT} by tools/viewer/embed_file.cmake; do not edit.\n"
  "#include <string_view>\n\nnamespace uavsim::sim {\nnamespace {\n"
  "const unsigned char kBundle[] = {\n${bytes}\n};\n}  // namespace\n\n"
  "std::string_view viewerBundle() {\n"
  "  return {reinterpret_cast<const char*>(kBundle), ${size}};\n}\n\n}  // namespace uavsim::sim\n")
