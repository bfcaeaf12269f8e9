# Writes OUT, a C++ source holding the text of every IDL file given in IDL_FILES (a ;-list), for
# the MCAP export's schemas: run at build time, so an edited .idl is embedded on the next build.
#   cmake -DOUT=file.cpp -DIDL_FILES="a.idl;b.idl" -P embed_idl.cmake
set(body "")
foreach(idl ${IDL_FILES})
  file(READ ${idl} text)
  get_filename_component(name ${idl} NAME)
  string(FIND "${text}" ")swiftlet_idl\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${idl} contains the raw-string delimiter )swiftlet_idl\"")
  endif()
  string(APPEND body "      {\"${name}\", R\"swiftlet_idl(${text})swiftlet_idl\"},\n")
endforeach()
file(WRITE ${OUT}.tmp "// Generated from idl/swiftlet/*.idl by tools/mcap/embed_idl.cmake; not committed.
#include \"tools/mcap/idl_texts.hpp\"

namespace swiftlet::mcap {

const std::vector<IdlFile>& idl_files() {
  static const std::vector<IdlFile> files{
${body}  };
  return files;
}

}  // namespace swiftlet::mcap
")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.tmp)
