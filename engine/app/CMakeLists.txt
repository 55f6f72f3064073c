file(GLOB AMOEBA_APP_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(amoeba ${AMOEBA_APP_SOURCES})
target_include_directories(amoeba PRIVATE ${CMAKE_SOURCE_DIR}/engine)
target_link_libraries(amoeba PRIVATE amoeba_engine amoeba_analysis amoeba_sweep amoeba_warnings)
