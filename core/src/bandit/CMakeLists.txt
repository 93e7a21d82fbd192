target_sources(skylink_core PRIVATE
  arm_checks.cpp
  bandit_rng.cpp
  discounted_ucb_policy.cpp
  fixed_policy.cpp
  policy_factory.cpp
  random_policy.cpp
  sliding_window_ucb_policy.cpp
  thompson_policy.cpp
  ucb_policy.cpp)
