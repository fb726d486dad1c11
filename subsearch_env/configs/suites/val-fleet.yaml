# Frozen benchmark suite 'val-fleet', version 1. It never changes once published:
# results name this suite, its version and the code's version; a new draw is a new
# version. Drawn by scripts/make_suites.py with the shipped configs/generator.yaml;
# each entry holds its whole scenario, so later code defaults cannot change it.
# Reproduce one entry: subsearch scenario --seed SEED --out s.yaml [--fleet]
# (with the generator of the code version that drew the suite).
#
# 24 fleet instances from generator seeds 400,000..499,999. Tags at the last known position: sea;
# shallow (< 1000 m), mid, deep (>= 3000 m); slope (seabed gradient >= 0.05); neutral (>= 50% of a
# 300-particle drift at neutral buoyancy); long_contact (>= 2 h since contact); the device, or
# devices-N and targets-K.
suite: val-fleet
version: 1
fleet: true
episode_seed: 0
description: '24 fleet instances from generator seeds 400,000..499,999. Tags at the last known position:
  sea; shallow (< 1000 m), mid, deep (>= 3000 m); slope (seabed gradient >= 0.05); neutral (>= 50% of
  a 300-particle drift at neutral buoyancy); long_contact (>= 2 h since contact); the device, or devices-N
  and targets-K.'
entries:
- id: val-fleet-000
  seed: 400000
  tags: [ionian, deep, slope, neutral, devices-2, targets-3]
  scenario:
    name: gen-400000
    description: 'Drawn by the scenario generator (generator) with seed 400000: ionian, teos10_xyz density,
      a dive to 152 m over 3148 m of water, 0.33 h since contact.'
    host_ship: {lat_deg: 38.1856, lon_deg: 19.7109}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 2.5, from_deg: 304.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.1, period_s: 1.4, toward_deg: 124.6, wavelength_m: null}
      - {height_m: 0.15, period_s: 8.4, toward_deg: 291.1, wavelength_m: null}
      current:
        speed_mps: 0.193
        toward_deg: 193.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.92, 0.848, 0.725, 0.476, 0.291, 0.202, 0.19, 0.189]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.552
      ingress_rate_m3ps: 0.00598
      ingress_limit_m3: 0.213
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 881.1, last_known_east_m: 1501.7, last_known_depth_m: 152.0, depth_std_m: 23.0,
      time_since_contact_s: 1195.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 41.2}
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
  env:
    device: rov
    devices: [rov, sonar]
    n_targets: 3
- id: val-fleet-001
  seed: 400001
  tags: [ionian, mid, devices-3, targets-2]
  scenario:
    name: gen-400001
    description: 'Drawn by the scenario generator (generator) with seed 400001: ionian, teos10_xyz density,
      a dive to 145 m over 1009 m of water, 0.15 h since contact.'
    host_ship: {lat_deg: 39.2075, lon_deg: 19.0987}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.2, from_deg: 64.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.89, period_s: 4.5, toward_deg: 244.1, wavelength_m: null}
      - {height_m: 1.49, period_s: 8.5, toward_deg: 38.5, wavelength_m: null}
      current:
        speed_mps: 0.278
        toward_deg: 124.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.87, 0.758, 0.578, 0.27, 0.104, 0.057, 0.055, 0.055]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.569
      ingress_rate_m3ps: 0.00554
      ingress_limit_m3: 0.688
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1177.4, last_known_east_m: 1613.4, last_known_depth_m: 145.0, depth_std_m: 23.0,
      time_since_contact_s: 554.0, cruise_speed_mps: 1.0278, heading_deg: 317.2, heading_std_deg: 12.2}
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
  env:
    device: rov
    devices: [rov, auv, sonar]
    n_targets: 2
- id: val-fleet-002
  seed: 400002
  tags: [caribbean, deep, neutral, devices-1, targets-1]
  scenario:
    name: gen-400002
    description: 'Drawn by the scenario generator (generator) with seed 400002: caribbean, teos10_xyz
      density, a dive to 895 m over 4026 m of water, 0.23 h since contact.'
    host_ship: {lat_deg: 13.5763, lon_deg: -74.1933}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.2, from_deg: 86.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.7, period_s: 7.9, toward_deg: 266.8, wavelength_m: null}
      - {height_m: 2.43, period_s: 11.0, toward_deg: 266.0, wavelength_m: null}
      current:
        speed_mps: 0.267
        toward_deg: 284.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.931, 0.868, 0.757, 0.518, 0.314, 0.192, 0.166, 0.165]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.567
      ingress_rate_m3ps: 0.000956
      ingress_limit_m3: 0.123
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2580.7, last_known_east_m: 1590.7, last_known_depth_m: 895.0, depth_std_m: 25.0,
      time_since_contact_s: 845.0, cruise_speed_mps: 1.0278, heading_deg: 164.9, heading_std_deg: 35.4}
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
  env:
    device: rov
    devices: [sonar]
    n_targets: 1
- id: val-fleet-003
  seed: 400003
  tags: [caribbean, deep, devices-3, targets-3]
  scenario:
    name: gen-400003
    description: 'Drawn by the scenario generator (generator) with seed 400003: caribbean, teos10_xyz
      density, a dive to 144 m over 3911 m of water, 0.36 h since contact.'
    host_ship: {lat_deg: 12.8716, lon_deg: -74.5955}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.1, from_deg: 87.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.65, period_s: 7.8, toward_deg: 267.8, wavelength_m: null}
      - {height_m: 1.73, period_s: 12.5, toward_deg: 244.4, wavelength_m: null}
      current:
        speed_mps: 0.26
        toward_deg: 251.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.881, 0.778, 0.611, 0.316, 0.147, 0.095, 0.092, 0.092]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.621
      ingress_rate_m3ps: 0.0117
      ingress_limit_m3: 0.626
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1461.2, last_known_east_m: 4308.9, last_known_depth_m: 144.0, depth_std_m: 12.0,
      time_since_contact_s: 1303.0, cruise_speed_mps: 1.0278, heading_deg: 273.2, heading_std_deg: 13.0}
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
  env:
    device: rov
    devices: [sonar, rov, auv]
    n_targets: 3
- id: val-fleet-004
  seed: 400004
  tags: [ionian, mid, devices-3, targets-2]
  scenario:
    name: gen-400004
    description: 'Drawn by the scenario generator (generator) with seed 400004: ionian, teos10 density,
      a dive to 179 m over 1126 m of water, 0.37 h since contact.'
    host_ship: {lat_deg: 39.0942, lon_deg: 18.7359}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 13.8, from_deg: 164.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 3.57, period_s: 9.1, toward_deg: 344.3, wavelength_m: null}
      - {height_m: 0.55, period_s: 7.2, toward_deg: 251.3, wavelength_m: null}
      current:
        speed_mps: 0.101
        toward_deg: 179.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.892, 0.797, 0.643, 0.367, 0.204, 0.151, 0.148, 0.148]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.518
      ingress_rate_m3ps: 0.00361
      ingress_limit_m3: 0.672
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 4738.6, last_known_east_m: 1229.7, last_known_depth_m: 179.0, depth_std_m: 27.0,
      time_since_contact_s: 1341.0, cruise_speed_mps: 1.0278, heading_deg: 75.5, heading_std_deg: 27.7}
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
  env:
    device: rov
    devices: [rov, sonar, auv]
    n_targets: 2
- id: val-fleet-005
  seed: 400005
  tags: [ionian, deep, devices-2, targets-3]
  scenario:
    name: gen-400005
    description: 'Drawn by the scenario generator (generator) with seed 400005: ionian, paper density,
      a dive to 495 m over 3840 m of water, 0.10 h since contact.'
    host_ship: {lat_deg: 36.3236, lon_deg: 18.3475}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 3.3, from_deg: 344.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.22, period_s: 2.3, toward_deg: 164.6, wavelength_m: null}
      - {height_m: 0.69, period_s: 6.6, toward_deg: 258.3, wavelength_m: null}
      current:
        speed_mps: 0.102
        toward_deg: 236.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.863, 0.746, 0.564, 0.27, 0.129, 0.096, 0.095, 0.095]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.605
      ingress_rate_m3ps: 0.0184
      ingress_limit_m3: 0.337
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 511.2, last_known_east_m: 55.4, last_known_depth_m: 495.0, depth_std_m: 14.0,
      time_since_contact_s: 365.0, cruise_speed_mps: 1.0278, heading_deg: 344.3, heading_std_deg: 25.4}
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
  env:
    device: rov
    devices: [rov, sonar]
    n_targets: 3
- id: val-fleet-006
  seed: 400007
  tags: [ionian, mid, long_contact, devices-3, targets-2]
  scenario:
    name: gen-400007
    description: 'Drawn by the scenario generator (generator) with seed 400007: ionian, teos10 density,
      a dive to 95 m over 1146 m of water, 5.04 h since contact.'
    host_ship: {lat_deg: 39.0317, lon_deg: 19.1618}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.6, from_deg: 345.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.34, period_s: 5.0, toward_deg: 165.0, wavelength_m: null}
      - {height_m: 1.33, period_s: 6.2, toward_deg: 66.0, wavelength_m: null}
      current:
        speed_mps: 0.197
        toward_deg: 104.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.912, 0.833, 0.7, 0.441, 0.262, 0.186, 0.177, 0.177]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.51
      ingress_rate_m3ps: 0.00315
      ingress_limit_m3: 0.376
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 133.5, last_known_east_m: -4246.8, last_known_depth_m: 95.0, depth_std_m: 33.0,
      time_since_contact_s: 18135.0, cruise_speed_mps: 1.0278, heading_deg: 168.3, heading_std_deg: 15.7}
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
  env:
    device: rov
    devices: [rov, auv, sonar]
    n_targets: 2
- id: val-fleet-007
  seed: 400008
  tags: [ionian, deep, devices-2, targets-3]
  scenario:
    name: gen-400008
    description: 'Drawn by the scenario generator (generator) with seed 400008: ionian, teos10 density,
      a dive to 86 m over 3344 m of water, 1.17 h since contact.'
    host_ship: {lat_deg: 36.5707, lon_deg: 17.0738}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.1, from_deg: 9.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.31, period_s: 5.4, toward_deg: 189.9, wavelength_m: null}
      - {height_m: 1.28, period_s: 6.1, toward_deg: 37.6, wavelength_m: null}
      current:
        speed_mps: 0.086
        toward_deg: 117.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.865, 0.75, 0.57, 0.278, 0.138, 0.105, 0.103, 0.103]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.569
      ingress_rate_m3ps: 0.00606
      ingress_limit_m3: 0.753
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2271.6, last_known_east_m: 1008.2, last_known_depth_m: 86.0, depth_std_m: 14.0,
      time_since_contact_s: 4218.0, cruise_speed_mps: 1.0278, heading_deg: 49.6, heading_std_deg: 17.1}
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
  env:
    device: rov
    devices: [sonar, auv]
    n_targets: 3
- id: val-fleet-008
  seed: 400009
  tags: [ionian, deep, devices-1, targets-3]
  scenario:
    name: gen-400009
    description: 'Drawn by the scenario generator (generator) with seed 400009: ionian, paper density,
      a dive to 312 m over 3399 m of water, 0.19 h since contact.'
    host_ship: {lat_deg: 36.3736, lon_deg: 16.6602}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.1, from_deg: 158.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.23, period_s: 4.7, toward_deg: 338.0, wavelength_m: null}
      - {height_m: 0.62, period_s: 7.8, toward_deg: 209.3, wavelength_m: null}
      current:
        speed_mps: 0.303
        toward_deg: 183.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.697, 0.493, 0.264, 0.092, 0.074, 0.074, 0.074, 0.074]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.64
      ingress_rate_m3ps: 0.000601
      ingress_limit_m3: 0.944
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -938.0, last_known_east_m: 1164.4, last_known_depth_m: 312.0, depth_std_m: 39.0,
      time_since_contact_s: 696.0, cruise_speed_mps: 1.0278, heading_deg: 153.7, heading_std_deg: 22.0}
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
  env:
    device: rov
    devices: [rov]
    n_targets: 3
- id: val-fleet-009
  seed: 400010
  tags: [caribbean, mid, devices-2, targets-3]
  scenario:
    name: gen-400010
    description: 'Drawn by the scenario generator (generator) with seed 400010: caribbean, teos10_xyz
      density, a dive to 502 m over 1585 m of water, 1.14 h since contact.'
    host_ship: {lat_deg: 14.6426, lon_deg: -62.9051}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.3, from_deg: 48.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.83, period_s: 4.1, toward_deg: 228.7, wavelength_m: null}
      - {height_m: 1.32, period_s: 7.1, toward_deg: 293.5, wavelength_m: null}
      current:
        speed_mps: 0.374
        toward_deg: 257.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.94, 0.885, 0.785, 0.558, 0.341, 0.184, 0.137, 0.135]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.619
      ingress_rate_m3ps: 0.00445
      ingress_limit_m3: 0.435
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2135.5, last_known_east_m: -1999.1, last_known_depth_m: 502.0, depth_std_m: 37.0,
      time_since_contact_s: 4113.0, cruise_speed_mps: 1.0278, heading_deg: 310.1, heading_std_deg: 20.1}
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
  env:
    device: rov
    devices: [rov, sonar]
    n_targets: 3
- id: val-fleet-010
  seed: 400011
  tags: [caribbean, deep, neutral, long_contact, devices-1, targets-2]
  scenario:
    name: gen-400011
    description: 'Drawn by the scenario generator (generator) with seed 400011: caribbean, teos10 density,
      a dive to 188 m over 5005 m of water, 2.28 h since contact.'
    host_ship: {lat_deg: 13.9532, lon_deg: -66.5386}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.4, from_deg: 78.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.72, period_s: 6.2, toward_deg: 258.5, wavelength_m: null}
      - {height_m: 0.92, period_s: 7.2, toward_deg: 289.7, wavelength_m: null}
      current:
        speed_mps: 0.396
        toward_deg: 307.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.867, 0.753, 0.569, 0.257, 0.089, 0.043, 0.041, 0.041]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.594
      ingress_rate_m3ps: 0.0118
      ingress_limit_m3: 0.091
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1672.3, last_known_east_m: -1193.0, last_known_depth_m: 188.0, depth_std_m: 30.0,
      time_since_contact_s: 8194.0, cruise_speed_mps: 1.0278, heading_deg: 31.5, heading_std_deg: 25.4}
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
  env:
    device: rov
    devices: [sonar]
    n_targets: 2
- id: val-fleet-011
  seed: 400012
  tags: [ionian, mid, slope, devices-2, targets-2]
  scenario:
    name: gen-400012
    description: 'Drawn by the scenario generator (generator) with seed 400012: ionian, teos10_xyz density,
      a dive to 231 m over 1812 m of water, 0.23 h since contact.'
    host_ship: {lat_deg: 37.6354, lon_deg: 20.5041}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 3.8, from_deg: 284.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.17, period_s: 1.8, toward_deg: 104.0, wavelength_m: null}
      - {height_m: 1.11, period_s: 5.2, toward_deg: 226.6, wavelength_m: null}
      current:
        speed_mps: 0.276
        toward_deg: 201.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.811, 0.666, 0.468, 0.24, 0.184, 0.179, 0.179, 0.179]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.526
      ingress_rate_m3ps: 0.000938
      ingress_limit_m3: 0.31
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2718.0, last_known_east_m: 2857.1, last_known_depth_m: 231.0, depth_std_m: 28.0,
      time_since_contact_s: 838.0, cruise_speed_mps: 1.0278, heading_deg: 185.8, heading_std_deg: 28.6}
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
  env:
    device: rov
    devices: [rov, auv]
    n_targets: 2
- id: val-fleet-012
  seed: 400013
  tags: [caribbean, mid, devices-3, targets-2]
  scenario:
    name: gen-400013
    description: 'Drawn by the scenario generator (generator) with seed 400013: caribbean, teos10 density,
      a dive to 491 m over 1963 m of water, 0.24 h since contact.'
    host_ship: {lat_deg: 15.8617, lon_deg: -62.755}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.0, from_deg: 57.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.12, period_s: 7.0, toward_deg: 237.4, wavelength_m: null}
      - {height_m: 2.32, period_s: 12.9, toward_deg: 288.0, wavelength_m: null}
      current:
        speed_mps: 0.637
        toward_deg: 271.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.893, 0.8, 0.646, 0.37, 0.205, 0.15, 0.146, 0.146]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.588
      ingress_rate_m3ps: 0.0152
      ingress_limit_m3: 0.812
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1654.8, last_known_east_m: 1644.9, last_known_depth_m: 491.0, depth_std_m: 17.0,
      time_since_contact_s: 853.0, cruise_speed_mps: 1.0278, heading_deg: 149.1, heading_std_deg: 35.9}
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
  env:
    device: rov
    devices: [rov, sonar, auv]
    n_targets: 2
- id: val-fleet-013
  seed: 400015
  tags: [caribbean, deep, devices-3, targets-2]
  scenario:
    name: gen-400015
    description: 'Drawn by the scenario generator (generator) with seed 400015: caribbean, teos10 density,
      a dive to 715 m over 4075 m of water, 0.74 h since contact.'
    host_ship: {lat_deg: 16.8182, lon_deg: -73.1142}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.7, from_deg: 85.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.47, period_s: 3.4, toward_deg: 265.3, wavelength_m: null}
      - {height_m: 0.56, period_s: 11.0, toward_deg: 285.0, wavelength_m: null}
      current:
        speed_mps: 0.95
        toward_deg: 273.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.813, 0.668, 0.469, 0.234, 0.174, 0.169, 0.169, 0.169]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.627
      ingress_rate_m3ps: 0.0131
      ingress_limit_m3: 0.998
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 510.4, last_known_east_m: -762.4, last_known_depth_m: 715.0, depth_std_m: 15.0,
      time_since_contact_s: 2654.0, cruise_speed_mps: 1.0278, heading_deg: 331.5, heading_std_deg: 44.5}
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
  env:
    device: rov
    devices: [rov, auv, sonar]
    n_targets: 2
- id: val-fleet-014
  seed: 400016
  tags: [ionian, mid, long_contact, devices-2, targets-3]
  scenario:
    name: gen-400016
    description: 'Drawn by the scenario generator (generator) with seed 400016: ionian, paper density,
      a dive to 348 m over 1892 m of water, 5.77 h since contact.'
    host_ship: {lat_deg: 38.5641, lon_deg: 19.7195}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.9, from_deg: 240.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.46, period_s: 7.3, toward_deg: 60.0, wavelength_m: null}
      - {height_m: 1.32, period_s: 7.3, toward_deg: 89.8, wavelength_m: null}
      current:
        speed_mps: 0.394
        toward_deg: 311.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.812, 0.666, 0.468, 0.239, 0.182, 0.178, 0.178, 0.178]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.636
      ingress_rate_m3ps: 0.00326
      ingress_limit_m3: 0.467
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1108.3, last_known_east_m: -3227.0, last_known_depth_m: 348.0, depth_std_m: 33.0,
      time_since_contact_s: 20782.0, cruise_speed_mps: 1.0278, heading_deg: 342.3, heading_std_deg: 13.0}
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
  env:
    device: rov
    devices: [auv, sonar]
    n_targets: 3
- id: val-fleet-015
  seed: 400017
  tags: [ionian, mid, neutral, long_contact, devices-2, targets-2]
  scenario:
    name: gen-400017
    description: 'Drawn by the scenario generator (generator) with seed 400017: ionian, paper density,
      a dive to 89 m over 2149 m of water, 3.52 h since contact.'
    host_ship: {lat_deg: 37.508, lon_deg: 15.6864}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.7, from_deg: 84.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.63, period_s: 3.6, toward_deg: 264.6, wavelength_m: null}
      - {height_m: 1.45, period_s: 8.8, toward_deg: 7.3, wavelength_m: null}
      current:
        speed_mps: 0.4
        toward_deg: 246.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.846, 0.72, 0.532, 0.268, 0.17, 0.155, 0.155, 0.155]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.617
      ingress_rate_m3ps: 0.00572
      ingress_limit_m3: 0.181
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 176.9, last_known_east_m: 10.5, last_known_depth_m: 89.0, depth_std_m: 34.0,
      time_since_contact_s: 12673.0, cruise_speed_mps: 1.0278, heading_deg: 208.3, heading_std_deg: 20.8}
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
  env:
    device: rov
    devices: [rov, sonar]
    n_targets: 2
- id: val-fleet-016
  seed: 400018
  tags: [caribbean, deep, devices-3, targets-3]
  scenario:
    name: gen-400018
    description: 'Drawn by the scenario generator (generator) with seed 400018: caribbean, teos10 density,
      a dive to 281 m over 4686 m of water, 0.40 h since contact.'
    host_ship: {lat_deg: 12.8836, lon_deg: -65.4786}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.8, from_deg: 54.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.4, period_s: 2.8, toward_deg: 234.7, wavelength_m: null}
      - {height_m: 1.4, period_s: 9.7, toward_deg: 229.7, wavelength_m: null}
      current:
        speed_mps: 0.64
        toward_deg: 265.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.892, 0.798, 0.643, 0.361, 0.19, 0.132, 0.127, 0.127]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.619
      ingress_rate_m3ps: 0.0075
      ingress_limit_m3: 0.926
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1218.0, last_known_east_m: -1749.4, last_known_depth_m: 281.0, depth_std_m: 19.0,
      time_since_contact_s: 1424.0, cruise_speed_mps: 1.0278, heading_deg: 89.1, heading_std_deg: 28.6}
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
  env:
    device: rov
    devices: [auv, rov, sonar]
    n_targets: 3
- id: val-fleet-017
  seed: 400021
  tags: [ionian, shallow, devices-2, targets-1]
  scenario:
    name: gen-400021
    description: 'Drawn by the scenario generator (generator) with seed 400021: ionian, paper density,
      a dive to 102 m over 433 m of water, 1.05 h since contact.'
    host_ship: {lat_deg: 37.9327, lon_deg: 20.5419}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 2.3, from_deg: 272.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.09, period_s: 1.4, toward_deg: 92.1, wavelength_m: null}
      - {height_m: 1.48, period_s: 6.1, toward_deg: 314.4, wavelength_m: null}
      current:
        speed_mps: 0.093
        toward_deg: 139.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.807, 0.657, 0.452, 0.209, 0.148, 0.142, 0.142, 0.142]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.585
      ingress_rate_m3ps: 0.00119
      ingress_limit_m3: 0.391
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 419.1, last_known_east_m: -2389.8, last_known_depth_m: 102.0, depth_std_m: 13.0,
      time_since_contact_s: 3769.0, cruise_speed_mps: 1.0278, heading_deg: 48.1, heading_std_deg: 43.8}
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
  env:
    device: rov
    devices: [sonar, rov]
    n_targets: 1
- id: val-fleet-018
  seed: 400023
  tags: [caribbean, mid, devices-3, targets-1]
  scenario:
    name: gen-400023
    description: 'Drawn by the scenario generator (generator) with seed 400023: caribbean, teos10 density,
      a dive to 141 m over 1698 m of water, 0.12 h since contact.'
    host_ship: {lat_deg: 11.737, lon_deg: -68.3712}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.6, from_deg: 91.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.98, period_s: 7.0, toward_deg: 271.8, wavelength_m: null}
      - {height_m: 2.08, period_s: 8.8, toward_deg: 289.6, wavelength_m: null}
      current:
        speed_mps: 0.649
        toward_deg: 244.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.898, 0.807, 0.658, 0.384, 0.213, 0.152, 0.147, 0.147]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.618
      ingress_rate_m3ps: 0.00216
      ingress_limit_m3: 0.34
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3345.4, last_known_east_m: 1796.4, last_known_depth_m: 141.0, depth_std_m: 19.0,
      time_since_contact_s: 428.0, cruise_speed_mps: 1.0278, heading_deg: 245.2, heading_std_deg: 17.0}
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
  env:
    device: rov
    devices: [rov, auv, sonar]
    n_targets: 1
- id: val-fleet-019
  seed: 400025
  tags: [caribbean, mid, slope, devices-1, targets-2]
  scenario:
    name: gen-400025
    description: 'Drawn by the scenario generator (generator) with seed 400025: caribbean, teos10_xyz
      density, a dive to 91 m over 1509 m of water, 1.89 h since contact.'
    host_ship: {lat_deg: 11.2402, lon_deg: -67.047}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.5, from_deg: 89.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.11, period_s: 7.1, toward_deg: 269.6, wavelength_m: null}
      - {height_m: 1.0, period_s: 12.6, toward_deg: 225.8, wavelength_m: null}
      current:
        speed_mps: 0.951
        toward_deg: 306.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.928, 0.861, 0.741, 0.478, 0.239, 0.081, 0.041, 0.039]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.656
      ingress_rate_m3ps: 0.00378
      ingress_limit_m3: 0.394
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -861.6, last_known_east_m: -1340.7, last_known_depth_m: 91.0, depth_std_m: 13.0,
      time_since_contact_s: 6786.0, cruise_speed_mps: 1.0278, heading_deg: 6.1, heading_std_deg: 42.6}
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
  env:
    device: rov
    devices: [sonar]
    n_targets: 2
- id: val-fleet-020
  seed: 400030
  tags: [caribbean, mid, slope, devices-1, targets-1]
  scenario:
    name: gen-400030
    description: 'Drawn by the scenario generator (generator) with seed 400030: caribbean, teos10 density,
      a dive to 732 m over 1681 m of water, 0.18 h since contact.'
    host_ship: {lat_deg: 21.1309, lon_deg: -73.7836}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.5, from_deg: 83.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.01, period_s: 4.6, toward_deg: 263.8, wavelength_m: null}
      - {height_m: 2.12, period_s: 7.9, toward_deg: 299.7, wavelength_m: null}
      current:
        speed_mps: 0.353
        toward_deg: 264.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.811, 0.659, 0.438, 0.145, 0.049, 0.037, 0.037, 0.037]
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
      ingress_rate_m3ps: 0.0151
      ingress_limit_m3: 0.537
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2844.5, last_known_east_m: 3931.0, last_known_depth_m: 732.0, depth_std_m: 25.0,
      time_since_contact_s: 638.0, cruise_speed_mps: 1.0278, heading_deg: 304.6, heading_std_deg: 11.1}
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
  env:
    device: rov
    devices: [auv]
    n_targets: 1
- id: val-fleet-021
  seed: 400071
  tags: [caribbean, shallow, long_contact, devices-2, targets-3]
  scenario:
    name: gen-400071
    description: 'Drawn by the scenario generator (generator) with seed 400071: caribbean, teos10 density,
      a dive to 234 m over 480 m of water, 2.47 h since contact.'
    host_ship: {lat_deg: 20.8521, lon_deg: -70.4931}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.3, from_deg: 47.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 3.3, period_s: 9.0, toward_deg: 227.6, wavelength_m: null}
      - {height_m: 2.15, period_s: 7.0, toward_deg: 294.5, wavelength_m: null}
      current:
        speed_mps: 0.994
        toward_deg: 257.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.908, 0.826, 0.688, 0.424, 0.245, 0.172, 0.164, 0.164]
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
      ingress_rate_m3ps: 0.000631
      ingress_limit_m3: 0.796
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -928.3, last_known_east_m: -3163.2, last_known_depth_m: 234.0, depth_std_m: 13.0,
      time_since_contact_s: 8893.0, cruise_speed_mps: 1.0278, heading_deg: 41.6, heading_std_deg: 42.2}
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
  env:
    device: rov
    devices: [auv, sonar]
    n_targets: 3
- id: val-fleet-022
  seed: 400075
  tags: [ionian, shallow, devices-1, targets-2]
  scenario:
    name: gen-400075
    description: 'Drawn by the scenario generator (generator) with seed 400075: ionian, teos10 density,
      a dive to 152 m over 522 m of water, 0.21 h since contact.'
    host_ship: {lat_deg: 38.9177, lon_deg: 17.2643}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 1.1, from_deg: 174.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.02, period_s: 0.6, toward_deg: 354.3, wavelength_m: null}
      - {height_m: 0.7, period_s: 8.8, toward_deg: 272.2, wavelength_m: null}
      current:
        speed_mps: 0.11
        toward_deg: 61.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.711, 0.511, 0.276, 0.083, 0.06, 0.059, 0.059, 0.059]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.554
      ingress_rate_m3ps: 0.00113
      ingress_limit_m3: 0.111
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1570.2, last_known_east_m: -4283.0, last_known_depth_m: 152.0, depth_std_m: 21.0,
      time_since_contact_s: 763.0, cruise_speed_mps: 1.0278, heading_deg: 187.2, heading_std_deg: 22.3}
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
  env:
    device: rov
    devices: [rov]
    n_targets: 2
- id: val-fleet-023
  seed: 400106
  tags: [caribbean, shallow, long_contact, devices-3, targets-3]
  scenario:
    name: gen-400106
    description: 'Drawn by the scenario generator (generator) with seed 400106: caribbean, teos10 density,
      a dive to 64 m over 237 m of water, 3.12 h since contact.'
    host_ship: {lat_deg: 17.6388, lon_deg: -63.2727}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.2, from_deg: 45.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.98, period_s: 4.8, toward_deg: 225.8, wavelength_m: null}
      - {height_m: 1.14, period_s: 9.1, toward_deg: 290.7, wavelength_m: null}
      current:
        speed_mps: 0.575
        toward_deg: 260.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.8, 0.643, 0.422, 0.149, 0.071, 0.064, 0.063, 0.063]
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
      ingress_rate_m3ps: 0.00382
      ingress_limit_m3: 0.529
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1088.7, last_known_east_m: 800.2, last_known_depth_m: 64.0, depth_std_m: 29.0,
      time_since_contact_s: 11237.0, cruise_speed_mps: 1.0278, heading_deg: 339.7, heading_std_deg: 26.1}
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
  env:
    device: rov
    devices: [sonar, rov, auv]
    n_targets: 3
