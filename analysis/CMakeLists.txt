# Reads run files (HDF5) only; never links the solver (amoeba_engine). Its headers are reached
# through ${CMAKE_BINARY_DIR}/rooms/analysis/analysis, a link to this folder, so neither the
# analysis nor what links only it sees sweep/ (tests/rooms: the arrows test).
file(GLOB AMOEBA_ANALYSIS_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(amoeba_analysis STATIC ${AMOEBA_ANALYSIS_SOURCES})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/rooms/analysis)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/rooms/analysis/analysis SYMBOLIC)
target_include_directories(amoeba_analysis PUBLIC ${CMAKE_BINARY_DIR}/rooms/analysis
                           PRIVATE ${CMAKE_SOURCE_DIR}/engine)
target_link_libraries(amoeba_analysis PUBLIC amoeba_h5 amoeba_input Eigen3::Eigen
                      nlohmann_json::nlohmann_json PRIVATE amoeba_cli amoeba_warnings)
