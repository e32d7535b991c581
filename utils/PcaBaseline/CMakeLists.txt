# utils/PcaBaseline: the PCA/SVD baseline (per-channel truncated SVD into a pcaBTF, random-access
# decode in C++ and OpenCL). btfcut::pca_baseline is the library the tests link; pca_baseline the CLI.
file(GLOB pca_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pca/*.cpp)
add_library(btfcut_pca_baseline STATIC ${pca_sources})
add_library(btfcut::pca_baseline ALIAS btfcut_pca_baseline)
target_include_directories(btfcut_pca_baseline PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(btfcut_pca_baseline PUBLIC btfcut::tools Eigen3::Eigen PRIVATE btfcut_warnings)
target_compile_definitions(btfcut_pca_baseline PRIVATE BTFCUT_VERSION="${PROJECT_VERSION}")

add_executable(pca_baseline main.cpp)
target_link_libraries(pca_baseline PRIVATE btfcut_pca_baseline btfcut_warnings)
