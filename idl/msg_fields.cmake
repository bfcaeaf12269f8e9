# Writes OUT, a C++ header with one visit_fields() per struct of the IDL files in IDL_FILES (a
# ;-list): each field in IDL order, by its IDL name, flagged wall-clock when its comment says
# "wall time". Run at build time, so a field added to an .idl reaches every user of
# common/msg_fields.hpp on the next build. Understands the IDL this project writes: one field a
# line, `type name;` or `type name[N];`, `//` comments.
#   cmake -DOUT=file.hpp -DIDL_FILES="a.idl;b.idl" -P msg_fields.cmake
set(body "")
foreach(idl ${IDL_FILES})
  file(STRINGS ${idl} lines)
  set(in_struct "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ ]*struct[ ]+([A-Za-z_][A-Za-z0-9_]*)[ ]*\\{")
      set(in_struct ${CMAKE_MATCH_1})
      string(APPEND body "template <class V>\nvoid visit_fields(const msg::${in_struct}& m, V&& v) {\n")
    elseif(in_struct AND line MATCHES "^[ ]*\\}[ ]*;")
      string(APPEND body "}\n\n")
      set(in_struct "")
    elseif(in_struct AND line MATCHES "^[ ]*[^ /;][^/;]*[ >]([A-Za-z_][A-Za-z0-9_]*)(\\[[0-9]+\\])?[ ]*;(.*)$")
      set(name ${CMAKE_MATCH_1})
      set(comment "${CMAKE_MATCH_3}")
      if(comment MATCHES "wall time")
        string(APPEND body "  v(Field{\"${name}\", kWallClock}, m.${name}());\n")
      else()
        string(APPEND body "  v(Field{\"${name}\"}, m.${name}());\n")
      endif()
    elseif(in_struct AND NOT line MATCHES "^[ ]*(//.*)?$")
      message(FATAL_ERROR "${idl}: a line of struct ${in_struct} that is neither a field nor a comment: ${line}")
    endif()
  endforeach()
endforeach()
file(WRITE ${OUT}.tmp "// Generated from idl/swiftlet/*.idl by idl/msg_fields.cmake; not committed. Included by
// common/msg_fields.hpp, which says what it is for.
namespace swiftlet {

${body}}  // namespace swiftlet
")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.tmp)
