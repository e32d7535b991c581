# btfcut_add_subdirectories(): adds every immediate subfolder that has a CMakeLists.txt, in sorted
# order, so that a new tool or test folder needs no edit of its parent.
function(btfcut_add_subdirectories)
  file(GLOB children LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child IN LISTS children)
    if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()
