target_sources(skylink_core PRIVATE
  exact_sampler.cpp
  mission.cpp
  mission_instants.cpp
  mission_plan.cpp
  mission_run.cpp
  mission_runner.cpp
  mission_world.cpp
  objective.cpp
  policy_spec.cpp
  replay_sampler.cpp
  reward.cpp
  segment_learner.cpp
  sweep.cpp)
