# Reads run files (HDF5) only; never links the solver (amoeba_engine).
file(GLOB AMOEBA_ANALYSIS_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(amoeba_analysis STATIC ${AMOEBA_ANALYSIS_SOURCES})
target_include_directories(amoeba_analysis PUBLIC ${CMAKE_SOURCE_DIR}
                           PRIVATE ${CMAKE_SOURCE_DIR}/engine)
target_link_libraries(amoeba_analysis PUBLIC amoeba_h5 amoeba_input Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE CLI11::CLI11 amoeba_warnings)
