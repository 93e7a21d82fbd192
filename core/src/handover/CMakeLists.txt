target_sources(skylink_core PRIVATE
  a3_link.cpp
  corner_states.cpp
  fading_process.cpp
  handover_procedure.cpp
  measurement_model.cpp
  neighbour_table.cpp
  tile_powers.cpp)
