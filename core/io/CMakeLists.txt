# The file formats, on top of core: project files, trajectory CSV, atomic writes, and the
# mapping from a project to the problem and options the solver takes.
target_sources(payload_io PRIVATE
  AtomicFile.cpp
  Project.cpp
  ProjectOptions.cpp
  ProjectProblem.cpp
  TrajectoryCsv.cpp
)
target_link_libraries(payload_io PRIVATE nlohmann_json::nlohmann_json)
