# Skylink end-to-end test scenario: deploy/config/paper.yaml (Table I of Azari, Hajijamali
# Arani and Rosas, "Mobile Cellular-Connected UAVs: Reinforcement Learning for Sky Limits")
# with a short mission (2 km in 40 segments instead of 10 km in 200) and no radio map, so
# that the service evaluates the link exactly and writes nothing to disk. Only the `mission`
# and `radio_map` sections differ from paper.yaml. docs/config.md gives each key's unit,
# allowed range and source.

network:
  layout: hex                     # "hex": generated hexagonal grid; "csv": cells_csv (assumption, docs/model.md)
  cells_csv: ""                   # cell plan file for layout csv, relative to this file (assumption, docs/model.md)
  isd_m: 1000                     # m, inter-site distance (paper Table I)
  area_m: [6000, 6000]            # m, width (x, east) and height (y, north), centred on 0 (paper Table I)
  bs_height_m: 25                 # m, base station antenna height h_b (paper Table I)
  tx_power_dBm: 46                # dBm per cell over all PRBs, P_b (paper Table I)
  prb_total: 50                   # PRBs per cell, n_t: 10 MHz LTE (assumption, docs/model.md)
  carrier_GHz: 2                  # GHz, carrier frequency f_c (paper Table I)
  sector_azimuths_deg: [30, 150, 270]  # deg CCW from east, one boresight per sector (TR 36.873)

antenna:
  elements: 8                     # vertical ULA elements N (assumption, docs/model.md)
  spacing_wavelengths: 0.5        # element spacing in wavelengths (assumption, docs/model.md)
  electrical_tilt_deg: 102        # deg, zenith convention, 90 = horizon: 12 deg down (assumption, docs/model.md)
  element_gain_dBi: 8             # dBi, maximum element gain G_E,max (TR 36.873 Table 7.1-1)
  array_gain: false               # true adds 10 log10 N; the paper normalises it away (assumption, docs/model.md)
  vertical_beamwidth_deg: 65      # deg, theta_3dB (TR 36.873 Table 7.1-1)
  horizontal_beamwidth_deg: 65    # deg, phi_3dB (TR 36.873 Table 7.1-1)
  vertical_sidelobe_dB: 30        # dB, side-lobe level limit SLA_v (TR 36.873 Table 7.1-1)
  front_back_ratio_dB: 30         # dB, front-to-back ratio A_m (TR 36.873 Table 7.1-1)

channel:
  nakagami_m_los: 3               # Nakagami shape m of LoS links (assumption, docs/model.md)
  nakagami_m_nlos: 1              # Nakagami shape m of NLoS links, 1 = Rayleigh (assumption, docs/model.md)
  noise_dBm_per_Hz: -174          # dBm/Hz, noise density N_0 = -204 dBW/Hz, no noise figure (paper Table I)

link:
  prb_uav: 1                      # PRBs assigned to the UAV, n_u (paper Section II-A)
  prb_bandwidth_Hz: 180000        # Hz per PRB, W (paper Table I)
  target_rate_bps: 100000         # bit/s, rate below which the UAV is disconnected, r_t (paper Table I)
  handover_hysteresis_dB: 0       # dB, A3-style offset; 0 = always the strongest cell (assumption, docs/model.md)
  rate_step: 0.75                 # trapezoid step in u = ln z of the ergodic-rate integral (assumption, docs/model.md)
  handover:                       # how the UAV changes cell: ideal or a3 (docs/model.md Section 10)
    model: ideal                       # "ideal": strongest mean cell at every sample (the paper); "a3": event A3 handovers (docs/model.md Section 10)
    l1_period_s: 0.04                  # s, L1 measurement period T_L1 (TR 36.839 5.2)
    l3_period_s: 0.2                   # s, L3 filtering and A3 evaluation period, a whole multiple of l1_period_s (TR 36.839 5.2)
    filter_coefficient: 4              # L3 filter k, a = 1/2^(k/4), 0 = off; {0..9, 11, 13, 15, 17, 19} (TS 36.331 5.5.3.2)
    a3_offset_dB: 2                    # dB, event A3 offset Off, in [-15, 15] (TS 36.331 5.5.4.4)
    hysteresis_dB: 0                   # dB, event A3 hysteresis Hys, in [0, 15] (TS 36.331 5.5.4.4)
    time_to_trigger_s: 0.16            # s, time-to-trigger, one of TimeToTrigger 0..5.12 s (TS 36.331 5.5.4.4)
    preparation_s: 0.05                # s, handover preparation, trigger to execution (TR 36.839 5.2)
    execution_s: 0.04                  # s, handover execution: data interrupted (TR 36.839 5.2)
    ping_pong_s: 1                     # s, T_pp: a handover back within it is a ping-pong (TR 36.839 5.2)
    measured_cells: 8                  # strongest cells measured besides the serving one (TS 36.133 8.1.2.2)
    fading: true                       # Nakagami-m fast fading on every measurement; false = mean powers (docs/model.md Section 10.1)
    los_state_distance_m: 50           # m, LoS state correlation distance, UMa (TR 38.901 7.6.3.1)
    rlf:                               # radio link monitoring (TS 36.133 7.6, TS 36.331 6.3.6)
      enabled: true                    # false = no radio link failure and no handover failure (docs/model.md Section 10.3)
      q_out_dB: -8                     # dB, Qout: mean serving SINR below it is out-of-sync (TS 36.133 7.6)
      q_in_dB: -6                      # dB, Qin: above it is in-sync, above q_out_dB (TS 36.133 7.6)
      n310: 1                          # out-of-sync indications that start T310, {1, 2, 3, 4, 6, 8, 10, 20} (TS 36.331 6.3.6)
      n311: 1                          # in-sync indications that stop T310, {1, 2, 3, 4, 5, 6, 8, 10} (TS 36.331 6.3.6)
      t310_s: 1                        # s, T310: expiry is a radio link failure, {0, 0.05, 0.1, 0.2, 0.5, 1, 2} (TS 36.331 6.3.6)
      reestablishment_s: 0.5           # s, failure to data on the strongest cell again (assumption, docs/model.md)

uav:
  altitude_m: 150                 # m, flying altitude h_u, within (22.5, 300] (paper Table I)
  v_min_mps: 1                    # m/s, slowest speed V_min (paper Table I)
  v_max_mps: 30                   # m/s, fastest speed V_max (paper Table I)
  v_step_mps: 1                   # m/s, spacing of the speed arms {1, 2, ..., 30} (assumption, docs/model.md)
  a_max_mps2: 5                   # m/s^2, largest acceleration a_max (paper Table I)
  power:                          # rotary-wing propulsion model (Zeng et al. 2019 Table I)
    blade_profile_power_W: 79.856      # W, blade profile power in hover P_0 (Zeng et al. 2019 Table I)
    induced_power_W: 88.628            # W, induced power in hover P_i (Zeng et al. 2019 Table I)
    tip_speed_mps: 120                 # m/s, rotor blade tip speed U_tip (Zeng et al. 2019 Table I)
    induced_velocity_mps: 4.03         # m/s, mean rotor induced velocity in hover v_0 (Zeng et al. 2019 Table I)
    fuselage_drag_ratio: 0.6           # fuselage drag ratio d_0 (Zeng et al. 2019 Table I)
    air_density_kg_per_m3: 1.225       # kg/m^3, air density rho (Zeng et al. 2019 Table I)
    rotor_solidity: 0.05               # rotor solidity s (Zeng et al. 2019 Table I)
    rotor_disc_area_m2: 0.503          # m^2, rotor disc area A (Zeng et al. 2019 Table I)

mission:
  path_length_m: 2000             # m, length of the flight (short for the tests; paper.yaml: 10000)
  segments: 40                    # learning segments m along the path (short for the tests; paper.yaml: 200)
  leg_length_m: 1000              # m, straight leg of the random-direction pattern (assumption, docs/model.md)
  boundary: reflect               # at the area edge: "reflect" or "redraw" the direction (assumption, docs/model.md)
  sample_spacing_m: 1             # m, distance between link samples along the path (assumption, docs/model.md)
  seed: 1                         # random seed of the trajectory, 0 to 2^64 - 1 (assumption, docs/model.md)

learning:
  beta_v: 1                       # reward weight of speed (mission time), beta_V (paper Eq. reward, Section V)
  beta_d: 1                       # reward weight of disconnectivity, beta_D (paper Eq. reward, Section V)
  beta_h: 1                       # reward cost of handovers, beta_H (paper Eq. reward, Section V)
  beta_p: 1                       # reward cost of propulsion power, beta_P (paper Eq. reward, Section V)
  beta_hof: 0                     # reward cost of a handover failure, beta_HOF; 0 = the paper (docs/model.md Section 10.5)
  beta_pp: 0                      # reward cost of a ping-pong, beta_PP; 0 = the paper (docs/model.md Section 10.5)
  c: 1                            # UCB exploration constant (paper Eq. UCB; docs/model.md)
  window_segments: 50             # segments remembered by sliding-window UCB (assumption, docs/model.md)
  discount: 0.95                  # forgetting factor of discounted UCB, in (0, 1] (assumption, docs/model.md)
  objective_weights: [0.25, 0.25, 0.25, 0.25]  # a_1..a_4 of f: time, power, disconnection, handovers; sum 1 (paper Section V)

radio_map:
  enabled: false                  # exact link model on every sample: no map to build (paper.yaml: true)
  step_m: 5                       # m, grid spacing of the radio map (assumption, docs/model.md)
  refine: true                    # border table at cell borders and hole edges, bicubic elsewhere; false = bilinear + exact at borders (docs/performance.md)
  cache_dir: none                 # no disk cache: the tests write nothing outside their temp dir
