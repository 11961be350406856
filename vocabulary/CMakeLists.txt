# shadowbench::vocabulary: the names the modules pass each other (channels, buffers, regions, passes,
# metrics, verdicts, exit codes), the input-error types and the file helpers. It sits below scene and
# image, so every module spells a contract the same way and a typo is a compile error, not a gate
# that is silently inconclusive.
add_library(shadowbench_vocabulary
  src/names.cpp
  src/metric_catalogue.cpp
  src/diagnostics.cpp
  src/files.cpp
)
add_library(shadowbench::vocabulary ALIAS shadowbench_vocabulary)
target_include_directories(shadowbench_vocabulary PUBLIC include ${SHADOWBENCH_SOURCE_DIR}/shaders)
target_link_libraries(shadowbench_vocabulary PUBLIC glm::glm nlohmann_json::nlohmann_json)

if(NOT SHADOWBENCH_FUZZ)
  add_subdirectory(tests)
endif()
