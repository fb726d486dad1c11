# Frozen benchmark suite 'test-moving', version 1. It never changes once published:
# results name this suite, its version and the code's version; a new draw is a new
# version. Drawn by scripts/make_suites.py with the shipped configs/generator.yaml;
# each entry holds its whole scenario, so later code defaults cannot change it.
# Reproduce one entry: subsearch scenario --seed SEED --out s.yaml [--fleet]
# (with the generator of the code version that drew the suite).
#
# 20 single-device instances from generator seeds 500,000..599,999. Tags at the last known
# position: sea; shallow (< 1000 m), mid, deep (>= 3000 m); slope (seabed gradient >= 0.05);
# neutral (>= 50% of a 300-particle drift at neutral buoyancy); long_contact (>= 2 h since
# contact); the device, or devices-N and targets-K. Every target keeps drifting while it is
# searched for (search.target_motion: drift; the generator's drift_probability 1).
suite: test-moving
version: 1
fleet: false
episode_seed: 0
description: '20 single-device instances from generator seeds 500,000..599,999. Tags at the last known
  position: sea; shallow (< 1000 m), mid, deep (>= 3000 m); slope (seabed gradient >= 0.05); neutral (>=
  50% of a 300-particle drift at neutral buoyancy); long_contact (>= 2 h since contact); the device, or
  devices-N and targets-K. Every target keeps drifting while it is searched for (search.target_motion:
  drift; the generator''s drift_probability 1).'
entries:
- id: test-moving-000
  seed: 500000
  tags: [caribbean, deep, long_contact, auv]
  scenario:
    name: gen-500000
    description: 'Drawn by the scenario generator (generator) with seed 500000: caribbean, teos10 density,
      a dive to 377 m over 4012 m of water, 3.56 h since contact.'
    host_ship: {lat_deg: 13.9273, lon_deg: -73.7641}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.0, from_deg: 99.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.53, period_s: 6.0, toward_deg: 279.7, wavelength_m: null}
      - {height_m: 0.59, period_s: 9.3, toward_deg: 275.7, wavelength_m: null}
      current:
        speed_mps: 0.548
        toward_deg: 276.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.75, 0.566, 0.33, 0.095, 0.053, 0.051, 0.051, 0.051]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.634
      ingress_rate_m3ps: 0.000601
      ingress_limit_m3: 0.834
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3534.3, last_known_east_m: -2825.3, last_known_depth_m: 377.0, depth_std_m: 35.0,
      time_since_contact_s: 12804.0, cruise_speed_mps: 1.0278, heading_deg: 102.7, heading_std_deg: 20.6}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.35
      wind_dir_std_deg: 25.0
      current_speed_rel_std: 0.5
      current_dir_std_deg: 30.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: auv
    devices: []
    n_targets: 1
- id: test-moving-001
  seed: 500001
  tags: [ionian, deep, auv]
  scenario:
    name: gen-500001
    description: 'Drawn by the scenario generator (generator) with seed 500001: ionian, teos10 density,
      a dive to 694 m over 3399 m of water, 0.14 h since contact.'
    host_ship: {lat_deg: 37.9333, lon_deg: 19.045}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 13.6, from_deg: 305.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 3.04, period_s: 8.2, toward_deg: 125.5, wavelength_m: null}
      - {height_m: 0.79, period_s: 5.4, toward_deg: 338.2, wavelength_m: null}
      current:
        speed_mps: 0.158
        toward_deg: 328.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.889, 0.793, 0.637, 0.365, 0.211, 0.165, 0.162, 0.162]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.503
      ingress_rate_m3ps: 0.00406
      ingress_limit_m3: 0.754
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2278.2, last_known_east_m: 977.2, last_known_depth_m: 694.0, depth_std_m: 15.0,
      time_since_contact_s: 505.0, cruise_speed_mps: 1.0278, heading_deg: 84.3, heading_std_deg: 43.2}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.25
      wind_dir_std_deg: 20.0
      current_speed_rel_std: 0.3
      current_dir_std_deg: 15.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: auv
    devices: []
    n_targets: 1
- id: test-moving-002
  seed: 500002
  tags: [caribbean, mid, slope, neutral, moving, long_contact, rov]
  scenario:
    name: gen-500002
    description: 'Drawn by the scenario generator (generator) with seed 500002: caribbean, teos10 density,
      a dive to 127 m over 2301 m of water, 4.71 h since contact.'
    host_ship: {lat_deg: 12.9649, lon_deg: -61.3916}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.5, from_deg: 98.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.41, period_s: 3.2, toward_deg: 278.9, wavelength_m: null}
      - {height_m: 1.69, period_s: 9.7, toward_deg: 286.4, wavelength_m: null}
      current:
        speed_mps: 0.531
        toward_deg: 292.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.758, 0.576, 0.338, 0.087, 0.035, 0.032, 0.032, 0.032]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.644
      ingress_rate_m3ps: 0.000579
      ingress_limit_m3: 0.202
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 191.4, last_known_east_m: -1126.9, last_known_depth_m: 127.0, depth_std_m: 31.0,
      time_since_contact_s: 16944.0, cruise_speed_mps: 1.0278, heading_deg: 159.6, heading_std_deg: 39.5}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.35
      wind_dir_std_deg: 25.0
      current_speed_rel_std: 0.5
      current_dir_std_deg: 30.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: rov
    devices: []
    n_targets: 1
- id: test-moving-003
  seed: 500003
  tags: [caribbean, deep, neutral, moving, long_contact, sonar]
  scenario:
    name: gen-500003
    description: 'Drawn by the scenario generator (generator) with seed 500003: caribbean, teos10_xyz
      density, a dive to 93 m over 4834 m of water, 2.27 h since contact.'
    host_ship: {lat_deg: 14.9021, lon_deg: -66.318}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.7, from_deg: 61.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.81, period_s: 6.1, toward_deg: 241.6, wavelength_m: null}
      - {height_m: 0.78, period_s: 10.6, toward_deg: 283.7, wavelength_m: null}
      current:
        speed_mps: 0.686
        toward_deg: 270.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.88, 0.776, 0.61, 0.328, 0.176, 0.134, 0.132, 0.132]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.613
      ingress_rate_m3ps: 0.0189
      ingress_limit_m3: 0.319
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 601.0, last_known_east_m: 3845.3, last_known_depth_m: 93.0, depth_std_m: 20.0,
      time_since_contact_s: 8180.0, cruise_speed_mps: 1.0278, heading_deg: 117.3, heading_std_deg: 12.3}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.35
      wind_dir_std_deg: 25.0
      current_speed_rel_std: 0.5
      current_dir_std_deg: 30.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: sonar
    devices: []
    n_targets: 1
- id: test-moving-004
  seed: 500007
  tags: [caribbean, deep, rov]
  scenario:
    name: gen-500007
    description: 'Drawn by the scenario generator (generator) with seed 500007: caribbean, teos10_xyz
      density, a dive to 707 m over 4990 m of water, 1.35 h since contact.'
    host_ship: {lat_deg: 13.4977, lon_deg: -67.5701}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.1, from_deg: 55.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.2, period_s: 5.1, toward_deg: 235.1, wavelength_m: null}
      - {height_m: 1.55, period_s: 11.4, toward_deg: 264.2, wavelength_m: null}
      current:
        speed_mps: 0.283
        toward_deg: 308.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.941, 0.886, 0.785, 0.553, 0.323, 0.143, 0.082, 0.078]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.641
      ingress_rate_m3ps: 0.00076
      ingress_limit_m3: 0.776
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1814.3, last_known_east_m: 2428.6, last_known_depth_m: 707.0, depth_std_m: 21.0,
      time_since_contact_s: 4853.0, cruise_speed_mps: 1.0278, heading_deg: 87.6, heading_std_deg: 34.2}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.35
      wind_dir_std_deg: 25.0
      current_speed_rel_std: 0.5
      current_dir_std_deg: 30.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: rov
    devices: []
    n_targets: 1
- id: test-moving-005
  seed: 500013
  tags: [caribbean, deep, moving, sonar]
  scenario:
    name: gen-500013
    description: 'Drawn by the scenario generator (generator) with seed 500013: caribbean, teos10_xyz
      density, a dive to 453 m over 4917 m of water, 0.61 h since contact.'
    host_ship: {lat_deg: 16.9204, lon_deg: -68.3632}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.8, from_deg: 57.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.47, period_s: 7.3, toward_deg: 237.3, wavelength_m: null}
      - {height_m: 0.8, period_s: 11.5, toward_deg: 282.9, wavelength_m: null}
      current:
        speed_mps: 0.803
        toward_deg: 307.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.942, 0.888, 0.791, 0.566, 0.344, 0.173, 0.116, 0.112]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.625
      ingress_rate_m3ps: 0.000655
      ingress_limit_m3: 0.856
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1160.6, last_known_east_m: 12.3, last_known_depth_m: 453.0, depth_std_m: 36.0,
      time_since_contact_s: 2179.0, cruise_speed_mps: 1.0278, heading_deg: 271.6, heading_std_deg: 35.3}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.35
      wind_dir_std_deg: 25.0
      current_speed_rel_std: 0.5
      current_dir_std_deg: 30.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: sonar
    devices: []
    n_targets: 1
- id: test-moving-006
  seed: 500014
  tags: [caribbean, deep, moving, sonar]
  scenario:
    name: gen-500014
    description: 'Drawn by the scenario generator (generator) with seed 500014: caribbean, teos10 density,
      a dive to 225 m over 4646 m of water, 0.10 h since contact.'
    host_ship: {lat_deg: 13.942, lon_deg: -69.8179}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.3, from_deg: 107.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.82, period_s: 4.4, toward_deg: 287.8, wavelength_m: null}
      - {height_m: 1.91, period_s: 12.0, toward_deg: 277.9, wavelength_m: null}
      current:
        speed_mps: 0.754
        toward_deg: 253.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.748, 0.563, 0.327, 0.091, 0.048, 0.046, 0.046, 0.046]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.572
      ingress_rate_m3ps: 0.0123
      ingress_limit_m3: 0.621
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1561.7, last_known_east_m: 1237.6, last_known_depth_m: 225.0, depth_std_m: 26.0,
      time_since_contact_s: 374.0, cruise_speed_mps: 1.0278, heading_deg: 298.7, heading_std_deg: 27.0}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.35
      wind_dir_std_deg: 25.0
      current_speed_rel_std: 0.5
      current_dir_std_deg: 30.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: sonar
    devices: []
    n_targets: 1
- id: test-moving-007
  seed: 500018
  tags: [ionian, mid, neutral, moving, long_contact, sonar]
  scenario:
    name: gen-500018
    description: 'Drawn by the scenario generator (generator) with seed 500018: ionian, paper density,
      a dive to 172 m over 2824 m of water, 2.76 h since contact.'
    host_ship: {lat_deg: 37.1289, lon_deg: 16.0394}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 3.0, from_deg: 231.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.16, period_s: 1.9, toward_deg: 51.5, wavelength_m: null}
      - {height_m: 0.12, period_s: 7.1, toward_deg: 55.1, wavelength_m: null}
      current:
        speed_mps: 0.17
        toward_deg: 177.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.731, 0.542, 0.317, 0.126, 0.101, 0.101, 0.101, 0.101]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.607
      ingress_rate_m3ps: 0.00544
      ingress_limit_m3: 0.076
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 680.9, last_known_east_m: 610.2, last_known_depth_m: 172.0, depth_std_m: 18.0,
      time_since_contact_s: 9922.0, cruise_speed_mps: 1.0278, heading_deg: 268.4, heading_std_deg: 37.1}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.25
      wind_dir_std_deg: 20.0
      current_speed_rel_std: 0.3
      current_dir_std_deg: 15.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: sonar
    devices: []
    n_targets: 1
- id: test-moving-008
  seed: 500021
  tags: [caribbean, deep, moving, auv]
  scenario:
    name: gen-500021
    description: 'Drawn by the scenario generator (generator) with seed 500021: caribbean, teos10 density,
      a dive to 133 m over 5635 m of water, 0.12 h since contact.'
    host_ship: {lat_deg: 18.1622, lon_deg: -59.6542}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.1, from_deg: 61.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.31, period_s: 2.7, toward_deg: 241.6, wavelength_m: null}
      - {height_m: 0.85, period_s: 12.7, toward_deg: 220.6, wavelength_m: null}
      current:
        speed_mps: 0.83
        toward_deg: 292.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.938, 0.881, 0.779, 0.557, 0.359, 0.231, 0.201, 0.2]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.633
      ingress_rate_m3ps: 0.00142
      ingress_limit_m3: 0.577
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3186.2, last_known_east_m: -2397.3, last_known_depth_m: 133.0, depth_std_m: 28.0,
      time_since_contact_s: 416.0, cruise_speed_mps: 1.0278, heading_deg: 283.8, heading_std_deg: 26.8}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.35
      wind_dir_std_deg: 25.0
      current_speed_rel_std: 0.5
      current_dir_std_deg: 30.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: auv
    devices: []
    n_targets: 1
- id: test-moving-009
  seed: 500023
  tags: [ionian, deep, neutral, moving, auv]
  scenario:
    name: gen-500023
    description: 'Drawn by the scenario generator (generator) with seed 500023: ionian, teos10 density,
      a dive to 816 m over 3228 m of water, 0.13 h since contact.'
    host_ship: {lat_deg: 38.275, lon_deg: 18.7483}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.5, from_deg: 133.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.09, period_s: 4.5, toward_deg: 313.3, wavelength_m: null}
      - {height_m: 1.43, period_s: 7.2, toward_deg: 229.0, wavelength_m: null}
      current:
        speed_mps: 0.362
        toward_deg: 312.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.833, 0.697, 0.493, 0.203, 0.095, 0.078, 0.077, 0.077]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.553
      ingress_rate_m3ps: 0.00277
      ingress_limit_m3: 0.085
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 69.3, last_known_east_m: 1681.2, last_known_depth_m: 816.0, depth_std_m: 37.0,
      time_since_contact_s: 466.0, cruise_speed_mps: 1.0278, heading_deg: 156.9, heading_std_deg: 10.9}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.25
      wind_dir_std_deg: 20.0
      current_speed_rel_std: 0.3
      current_dir_std_deg: 15.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: auv
    devices: []
    n_targets: 1
- id: test-moving-010
  seed: 500024
  tags: [ionian, mid, slope, neutral, moving, sonar]
  scenario:
    name: gen-500024
    description: 'Drawn by the scenario generator (generator) with seed 500024: ionian, paper density,
      a dive to 304 m over 2186 m of water, 1.20 h since contact.'
    host_ship: {lat_deg: 38.6033, lon_deg: 18.041}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.5, from_deg: 236.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.17, period_s: 7.0, toward_deg: 56.4, wavelength_m: null}
      - {height_m: 1.2, period_s: 8.0, toward_deg: 192.2, wavelength_m: null}
      current:
        speed_mps: 0.156
        toward_deg: 225.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.664, 0.455, 0.245, 0.121, 0.113, 0.113, 0.113, 0.113]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.598
      ingress_rate_m3ps: 0.00194
      ingress_limit_m3: 0.105
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -199.4, last_known_east_m: -963.8, last_known_depth_m: 304.0, depth_std_m: 28.0,
      time_since_contact_s: 4329.0, cruise_speed_mps: 1.0278, heading_deg: 200.9, heading_std_deg: 38.9}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.25
      wind_dir_std_deg: 20.0
      current_speed_rel_std: 0.3
      current_dir_std_deg: 15.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: sonar
    devices: []
    n_targets: 1
- id: test-moving-011
  seed: 500025
  tags: [ionian, deep, long_contact, rov]
  scenario:
    name: gen-500025
    description: 'Drawn by the scenario generator (generator) with seed 500025: ionian, teos10 density,
      a dive to 451 m over 3579 m of water, 5.47 h since contact.'
    host_ship: {lat_deg: 36.6273, lon_deg: 17.9828}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.5, from_deg: 267.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.41, period_s: 5.6, toward_deg: 87.1, wavelength_m: null}
      - {height_m: 0.58, period_s: 8.7, toward_deg: 89.4, wavelength_m: null}
      current:
        speed_mps: 0.096
        toward_deg: 176.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.84, 0.707, 0.506, 0.209, 0.089, 0.068, 0.068, 0.068]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.509
      ingress_rate_m3ps: 0.00281
      ingress_limit_m3: 0.348
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 229.6, last_known_east_m: 2925.4, last_known_depth_m: 451.0, depth_std_m: 37.0,
      time_since_contact_s: 19676.0, cruise_speed_mps: 1.0278, heading_deg: 246.2, heading_std_deg: 44.8}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.25
      wind_dir_std_deg: 20.0
      current_speed_rel_std: 0.3
      current_dir_std_deg: 15.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: rov
    devices: []
    n_targets: 1
- id: test-moving-012
  seed: 500026
  tags: [ionian, deep, neutral, moving, long_contact, sonar]
  scenario:
    name: gen-500026
    description: 'Drawn by the scenario generator (generator) with seed 500026: ionian, teos10_xyz density,
      a dive to 487 m over 3410 m of water, 2.68 h since contact.'
    host_ship: {lat_deg: 36.4855, lon_deg: 17.5822}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.5, from_deg: 132.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.76, period_s: 4.2, toward_deg: 312.3, wavelength_m: null}
      - {height_m: 1.18, period_s: 5.9, toward_deg: 262.6, wavelength_m: null}
      current:
        speed_mps: 0.177
        toward_deg: 1.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.908, 0.826, 0.687, 0.415, 0.223, 0.139, 0.129, 0.129]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.588
      ingress_rate_m3ps: 0.00913
      ingress_limit_m3: 0.139
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2147.0, last_known_east_m: 1903.6, last_known_depth_m: 487.0, depth_std_m: 23.0,
      time_since_contact_s: 9645.0, cruise_speed_mps: 1.0278, heading_deg: 128.1, heading_std_deg: 32.1}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.25
      wind_dir_std_deg: 20.0
      current_speed_rel_std: 0.3
      current_dir_std_deg: 15.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: sonar
    devices: []
    n_targets: 1
- id: test-moving-013
  seed: 500028
  tags: [caribbean, mid, slope, moving, sonar]
  scenario:
    name: gen-500028
    description: 'Drawn by the scenario generator (generator) with seed 500028: caribbean, teos10_xyz
      density, a dive to 123 m over 2722 m of water, 0.28 h since contact.'
    host_ship: {lat_deg: 20.5388, lon_deg: -69.0653}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.3, from_deg: 89.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 3.05, period_s: 8.5, toward_deg: 269.1, wavelength_m: null}
      - {height_m: 1.83, period_s: 7.7, toward_deg: 277.6, wavelength_m: null}
      current:
        speed_mps: 0.999
        toward_deg: 263.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.768, 0.599, 0.387, 0.186, 0.153, 0.152, 0.152, 0.152]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.644
      ingress_rate_m3ps: 0.00334
      ingress_limit_m3: 0.87
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1987.0, last_known_east_m: -4034.0, last_known_depth_m: 123.0, depth_std_m: 35.0,
      time_since_contact_s: 1023.0, cruise_speed_mps: 1.0278, heading_deg: 145.3, heading_std_deg: 42.2}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.35
      wind_dir_std_deg: 25.0
      current_speed_rel_std: 0.5
      current_dir_std_deg: 30.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: sonar
    devices: []
    n_targets: 1
- id: test-moving-014
  seed: 500030
  tags: [caribbean, deep, moving, auv]
  scenario:
    name: gen-500030
    description: 'Drawn by the scenario generator (generator) with seed 500030: caribbean, teos10_xyz
      density, a dive to 803 m over 5599 m of water, 0.84 h since contact.'
    host_ship: {lat_deg: 21.6495, lon_deg: -62.4963}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.1, from_deg: 67.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.61, period_s: 6.2, toward_deg: 247.5, wavelength_m: null}
      - {height_m: 0.77, period_s: 9.1, toward_deg: 243.7, wavelength_m: null}
      current:
        speed_mps: 0.203
        toward_deg: 265.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.881, 0.779, 0.613, 0.329, 0.173, 0.128, 0.125, 0.125]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.628
      ingress_rate_m3ps: 0.00224
      ingress_limit_m3: 0.771
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1608.0, last_known_east_m: -3590.0, last_known_depth_m: 803.0, depth_std_m: 22.0,
      time_since_contact_s: 3011.0, cruise_speed_mps: 1.0278, heading_deg: 313.6, heading_std_deg: 31.7}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.35
      wind_dir_std_deg: 25.0
      current_speed_rel_std: 0.5
      current_dir_std_deg: 30.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: auv
    devices: []
    n_targets: 1
- id: test-moving-015
  seed: 500031
  tags: [ionian, deep, neutral, moving, auv]
  scenario:
    name: gen-500031
    description: 'Drawn by the scenario generator (generator) with seed 500031: ionian, teos10_xyz density,
      a dive to 663 m over 3318 m of water, 0.18 h since contact.'
    host_ship: {lat_deg: 36.5224, lon_deg: 16.6694}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.6, from_deg: 16.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.45, period_s: 2.9, toward_deg: 196.5, wavelength_m: null}
      - {height_m: 1.02, period_s: 5.5, toward_deg: 296.0, wavelength_m: null}
      current:
        speed_mps: 0.345
        toward_deg: 19.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.748, 0.565, 0.337, 0.123, 0.089, 0.088, 0.088, 0.088]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.568
      ingress_rate_m3ps: 0.000645
      ingress_limit_m3: 0.16
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -3168.5, last_known_east_m: -1501.9, last_known_depth_m: 663.0, depth_std_m: 37.0,
      time_since_contact_s: 663.0, cruise_speed_mps: 1.0278, heading_deg: 311.6, heading_std_deg: 38.1}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.25
      wind_dir_std_deg: 20.0
      current_speed_rel_std: 0.3
      current_dir_std_deg: 15.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: auv
    devices: []
    n_targets: 1
- id: test-moving-016
  seed: 500032
  tags: [caribbean, mid, neutral, moving, auv]
  scenario:
    name: gen-500032
    description: 'Drawn by the scenario generator (generator) with seed 500032: caribbean, teos10_xyz
      density, a dive to 501 m over 1824 m of water, 0.21 h since contact.'
    host_ship: {lat_deg: 13.2884, lon_deg: -80.3741}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.8, from_deg: 107.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 3.3, period_s: 8.9, toward_deg: 287.7, wavelength_m: null}
      - {height_m: 2.32, period_s: 7.3, toward_deg: 292.5, wavelength_m: null}
      current:
        speed_mps: 0.247
        toward_deg: 271.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.877, 0.772, 0.605, 0.324, 0.178, 0.14, 0.138, 0.138]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.66
      ingress_rate_m3ps: 0.0155
      ingress_limit_m3: 0.193
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -257.0, last_known_east_m: 1876.8, last_known_depth_m: 501.0, depth_std_m: 38.0,
      time_since_contact_s: 765.0, cruise_speed_mps: 1.0278, heading_deg: 37.9, heading_std_deg: 12.6}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.35
      wind_dir_std_deg: 25.0
      current_speed_rel_std: 0.5
      current_dir_std_deg: 30.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: auv
    devices: []
    n_targets: 1
- id: test-moving-017
  seed: 500039
  tags: [ionian, deep, moving, rov]
  scenario:
    name: gen-500039
    description: 'Drawn by the scenario generator (generator) with seed 500039: ionian, teos10_xyz density,
      a dive to 826 m over 3522 m of water, 0.14 h since contact.'
    host_ship: {lat_deg: 36.9122, lon_deg: 18.1159}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 2.0, from_deg: 264.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.06, period_s: 1.2, toward_deg: 84.9, wavelength_m: null}
      - {height_m: 1.46, period_s: 8.6, toward_deg: 250.7, wavelength_m: null}
      current:
        speed_mps: 0.23
        toward_deg: 193.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.839, 0.708, 0.512, 0.234, 0.13, 0.114, 0.114, 0.114]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.516
      ingress_rate_m3ps: 0.00576
      ingress_limit_m3: 0.343
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 4648.4, last_known_east_m: -995.2, last_known_depth_m: 826.0, depth_std_m: 37.0,
      time_since_contact_s: 500.0, cruise_speed_mps: 1.0278, heading_deg: 156.9, heading_std_deg: 23.6}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.25
      wind_dir_std_deg: 20.0
      current_speed_rel_std: 0.3
      current_dir_std_deg: 15.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: rov
    devices: []
    n_targets: 1
- id: test-moving-018
  seed: 500040
  tags: [ionian, deep, neutral, moving, sonar]
  scenario:
    name: gen-500040
    description: 'Drawn by the scenario generator (generator) with seed 500040: ionian, teos10_xyz density,
      a dive to 105 m over 3007 m of water, 0.25 h since contact.'
    host_ship: {lat_deg: 36.759, lon_deg: 20.6487}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.5, from_deg: 267.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.34, period_s: 7.1, toward_deg: 87.2, wavelength_m: null}
      - {height_m: 0.6, period_s: 5.6, toward_deg: 68.4, wavelength_m: null}
      current:
        speed_mps: 0.07
        toward_deg: 132.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.659, 0.441, 0.213, 0.068, 0.057, 0.057, 0.057, 0.057]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.512
      ingress_rate_m3ps: 0.0181
      ingress_limit_m3: 0.119
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3344.0, last_known_east_m: -2.9, last_known_depth_m: 105.0, depth_std_m: 19.0,
      time_since_contact_s: 887.0, cruise_speed_mps: 1.0278, heading_deg: 137.2, heading_std_deg: 42.5}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.25
      wind_dir_std_deg: 20.0
      current_speed_rel_std: 0.3
      current_dir_std_deg: 15.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: sonar
    devices: []
    n_targets: 1
- id: test-moving-019
  seed: 500043
  tags: [ionian, mid, moving, auv]
  scenario:
    name: gen-500043
    description: 'Drawn by the scenario generator (generator) with seed 500043: ionian, teos10_xyz density,
      a dive to 65 m over 2875 m of water, 0.57 h since contact.'
    host_ship: {lat_deg: 37.7057, lon_deg: 17.7597}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.3, from_deg: 136.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.84, period_s: 6.1, toward_deg: 316.4, wavelength_m: null}
      - {height_m: 0.21, period_s: 8.8, toward_deg: 359.0, wavelength_m: null}
      current:
        speed_mps: 0.147
        toward_deg: 87.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.893, 0.798, 0.64, 0.346, 0.157, 0.086, 0.079, 0.079]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.581
      ingress_rate_m3ps: 0.00627
      ingress_limit_m3: 0.311
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1279.1, last_known_east_m: -452.1, last_known_depth_m: 65.0, depth_std_m: 27.0,
      time_since_contact_s: 2064.0, cruise_speed_mps: 1.0278, heading_deg: 84.3, heading_std_deg: 32.3}
    uncertainty:
      mode: physical
      wind_speed_rel_std: 0.25
      wind_dir_std_deg: 20.0
      current_speed_rel_std: 0.3
      current_dir_std_deg: 15.0
      wave_height_rel_std: 0.2
      noise_intensity: 0.002
      paper_stokes_range_mps: [-1.0, 1.0]
      paper_current_range_mps: [-1.0, 1.0]
      paper_wind_range_mps: [-0.87, 1.0]
    integration: {dt_s: 15.0, first_step_s: 0.5, max_time_s: 43200.0, rest_speed_mps: 0.002, trajectory_every: 10}
    randomisation: {variants: 16, wind_speed_10m_mps: null, wind_from_deg: null, current_speed_mps: null,
      current_toward_deg: null, last_known_north_m: null, last_known_east_m: null, time_since_contact_s: null}
    search: {target_motion: drift}
  env:
    device: auv
    devices: []
    n_targets: 1
