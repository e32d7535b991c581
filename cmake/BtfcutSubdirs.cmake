# btfcut_add_subdirectories(): adds every immediate subfolder that has a CMakeLists.txt, in sorted
# order, so that a new tool or test folder needs no edit of its parent. Folder names listed in
# BTFCUT_SKIP_COMPONENTS (e.g. -DBTFCUT_SKIP_COMPONENTS="Synthesizer;synthesizer") are left out, for
# building part of the tree while another part is broken.
set(BTFCUT_SKIP_COMPONENTS "" CACHE STRING "component folder names to leave out of the build")
function(btfcut_add_subdirectories)
  file(GLOB children LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child IN LISTS children)
    get_filename_component(folder ${child} NAME)
    if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt AND NOT folder IN_LIST BTFCUT_SKIP_COMPONENTS)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()
