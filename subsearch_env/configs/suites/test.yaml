# Frozen benchmark suite 'test', version 1. It never changes once published:
# results name this suite, its version and the code's version; a new draw is a new
# version. Drawn by scripts/make_suites.py with the shipped configs/generator.yaml;
# each entry holds its whole scenario, so later code defaults cannot change it.
# Reproduce one entry: subsearch scenario --seed SEED --out s.yaml [--fleet]
# (with the generator of the code version that drew the suite).
#
# 100 single-device instances from generator seeds 200,000..299,999. Tags at the last known
# position: sea; shallow (< 1000 m), mid, deep (>= 3000 m); slope (seabed gradient >= 0.05);
# neutral (>= 50% of a 300-particle drift at neutral buoyancy); long_contact (>= 2 h since
# contact); the device, or devices-N and targets-K.
suite: test
version: 1
fleet: false
episode_seed: 0
description: '100 single-device instances from generator seeds 200,000..299,999. Tags at the last known
  position: sea; shallow (< 1000 m), mid, deep (>= 3000 m); slope (seabed gradient >= 0.05); neutral (>=
  50% of a 300-particle drift at neutral buoyancy); long_contact (>= 2 h since contact); the device, or
  devices-N and targets-K.'
entries:
- id: test-000
  seed: 200000
  tags: [caribbean, deep, long_contact, rov]
  scenario:
    name: gen-200000
    description: 'Drawn by the scenario generator (generator) with seed 200000: caribbean, teos10_xyz
      density, a dive to 434 m over 3184 m of water, 2.28 h since contact.'
    host_ship: {lat_deg: 13.3431, lon_deg: -62.1791}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.2, from_deg: 60.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.98, period_s: 4.4, toward_deg: 240.4, wavelength_m: null}
      - {height_m: 0.67, period_s: 10.1, toward_deg: 294.4, wavelength_m: null}
      current:
        speed_mps: 0.423
        toward_deg: 296.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.853, 0.729, 0.539, 0.245, 0.116, 0.09, 0.089, 0.089]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.652
      ingress_rate_m3ps: 0.00636
      ingress_limit_m3: 0.518
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -3564.1, last_known_east_m: 1813.0, last_known_depth_m: 434.0, depth_std_m: 12.0,
      time_since_contact_s: 8206.0, cruise_speed_mps: 1.0278, heading_deg: 333.3, heading_std_deg: 13.4}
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
    devices: []
    n_targets: 1
- id: test-001
  seed: 200001
  tags: [ionian, shallow, rov]
  scenario:
    name: gen-200001
    description: 'Drawn by the scenario generator (generator) with seed 200001: ionian, teos10 density,
      a dive to 214 m over 750 m of water, 0.11 h since contact.'
    host_ship: {lat_deg: 39.5585, lon_deg: 18.4629}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.0, from_deg: 54.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.19, period_s: 1.9, toward_deg: 234.1, wavelength_m: null}
      - {height_m: 0.88, period_s: 7.3, toward_deg: 144.7, wavelength_m: null}
      current:
        speed_mps: 0.237
        toward_deg: 209.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.838, 0.704, 0.502, 0.209, 0.095, 0.076, 0.075, 0.075]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.572
      ingress_rate_m3ps: 0.00202
      ingress_limit_m3: 0.53
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -297.2, last_known_east_m: 3047.7, last_known_depth_m: 214.0, depth_std_m: 26.0,
      time_since_contact_s: 388.0, cruise_speed_mps: 1.0278, heading_deg: 196.9, heading_std_deg: 13.6}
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
    devices: []
    n_targets: 1
- id: test-002
  seed: 200002
  tags: [caribbean, deep, slope, auv]
  scenario:
    name: gen-200002
    description: 'Drawn by the scenario generator (generator) with seed 200002: caribbean, teos10 density,
      a dive to 955 m over 3399 m of water, 0.18 h since contact.'
    host_ship: {lat_deg: 14.8536, lon_deg: -77.3814}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.8, from_deg: 51.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.59, period_s: 3.7, toward_deg: 231.0, wavelength_m: null}
      - {height_m: 2.23, period_s: 7.8, toward_deg: 280.4, wavelength_m: null}
      current:
        speed_mps: 0.257
        toward_deg: 280.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.892, 0.797, 0.641, 0.362, 0.195, 0.14, 0.136, 0.136]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.622
      ingress_rate_m3ps: 0.0118
      ingress_limit_m3: 0.9
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -3769.6, last_known_east_m: 851.6, last_known_depth_m: 955.0, depth_std_m: 14.0,
      time_since_contact_s: 659.0, cruise_speed_mps: 1.0278, heading_deg: 333.5, heading_std_deg: 25.7}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-003
  seed: 200003
  tags: [caribbean, deep, slope, long_contact, auv]
  scenario:
    name: gen-200003
    description: 'Drawn by the scenario generator (generator) with seed 200003: caribbean, teos10 density,
      a dive to 286 m over 3711 m of water, 2.40 h since contact.'
    host_ship: {lat_deg: 22.3303, lon_deg: -72.1075}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.4, from_deg: 64.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.62, period_s: 3.7, toward_deg: 244.8, wavelength_m: null}
      - {height_m: 1.38, period_s: 11.0, toward_deg: 293.1, wavelength_m: null}
      current:
        speed_mps: 0.353
        toward_deg: 298.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.838, 0.708, 0.519, 0.265, 0.18, 0.17, 0.169, 0.169]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.565
      ingress_rate_m3ps: 0.00823
      ingress_limit_m3: 0.967
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1385.2, last_known_east_m: 160.5, last_known_depth_m: 286.0, depth_std_m: 25.0,
      time_since_contact_s: 8646.0, cruise_speed_mps: 1.0278, heading_deg: 330.2, heading_std_deg: 31.0}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-004
  seed: 200004
  tags: [caribbean, mid, sonar]
  scenario:
    name: gen-200004
    description: 'Drawn by the scenario generator (generator) with seed 200004: caribbean, teos10 density,
      a dive to 71 m over 2073 m of water, 0.30 h since contact.'
    host_ship: {lat_deg: 12.6288, lon_deg: -80.8024}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.0, from_deg: 70.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.39, period_s: 2.9, toward_deg: 250.6, wavelength_m: null}
      - {height_m: 1.97, period_s: 7.5, toward_deg: 288.7, wavelength_m: null}
      current:
        speed_mps: 0.34
        toward_deg: 278.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.87, 0.759, 0.584, 0.292, 0.145, 0.108, 0.106, 0.106]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.609
      ingress_rate_m3ps: 0.0172
      ingress_limit_m3: 0.509
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 107.2, last_known_east_m: -424.3, last_known_depth_m: 71.0, depth_std_m: 20.0,
      time_since_contact_s: 1085.0, cruise_speed_mps: 1.0278, heading_deg: 114.9, heading_std_deg: 20.5}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-005
  seed: 200005
  tags: [caribbean, mid, neutral, auv]
  scenario:
    name: gen-200005
    description: 'Drawn by the scenario generator (generator) with seed 200005: caribbean, teos10_xyz
      density, a dive to 252 m over 2024 m of water, 0.70 h since contact.'
    host_ship: {lat_deg: 17.1159, lon_deg: -76.0742}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.9, from_deg: 89.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.79, period_s: 4.0, toward_deg: 269.7, wavelength_m: null}
      - {height_m: 2.47, period_s: 10.6, toward_deg: 271.4, wavelength_m: null}
      current:
        speed_mps: 0.833
        toward_deg: 265.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.937, 0.879, 0.773, 0.529, 0.29, 0.106, 0.046, 0.042]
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
      ingress_rate_m3ps: 0.0156
      ingress_limit_m3: 0.111
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1293.2, last_known_east_m: 3004.4, last_known_depth_m: 252.0, depth_std_m: 35.0,
      time_since_contact_s: 2517.0, cruise_speed_mps: 1.0278, heading_deg: 326.5, heading_std_deg: 20.9}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-006
  seed: 200006
  tags: [caribbean, deep, rov]
  scenario:
    name: gen-200006
    description: 'Drawn by the scenario generator (generator) with seed 200006: caribbean, teos10 density,
      a dive to 884 m over 5603 m of water, 0.18 h since contact.'
    host_ship: {lat_deg: 21.807, lon_deg: -65.5514}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.8, from_deg: 108.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.36, period_s: 7.5, toward_deg: 288.7, wavelength_m: null}
      - {height_m: 1.93, period_s: 8.0, toward_deg: 251.6, wavelength_m: null}
      current:
        speed_mps: 0.293
        toward_deg: 278.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.938, 0.88, 0.776, 0.541, 0.318, 0.157, 0.11, 0.107]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.562
      ingress_rate_m3ps: 0.00692
      ingress_limit_m3: 0.974
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -3959.7, last_known_east_m: -937.7, last_known_depth_m: 884.0, depth_std_m: 40.0,
      time_since_contact_s: 641.0, cruise_speed_mps: 1.0278, heading_deg: 218.4, heading_std_deg: 23.0}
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
    devices: []
    n_targets: 1
- id: test-007
  seed: 200007
  tags: [caribbean, mid, long_contact, sonar]
  scenario:
    name: gen-200007
    description: 'Drawn by the scenario generator (generator) with seed 200007: caribbean, teos10_xyz
      density, a dive to 305 m over 2518 m of water, 4.72 h since contact.'
    host_ship: {lat_deg: 21.6452, lon_deg: -75.9621}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.5, from_deg: 49.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.3, period_s: 7.1, toward_deg: 229.5, wavelength_m: null}
      - {height_m: 1.58, period_s: 9.9, toward_deg: 241.3, wavelength_m: null}
      current:
        speed_mps: 0.491
        toward_deg: 305.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.94, 0.884, 0.783, 0.55, 0.32, 0.144, 0.086, 0.082]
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
      ingress_rate_m3ps: 0.000612
      ingress_limit_m3: 0.433
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1084.9, last_known_east_m: -39.5, last_known_depth_m: 305.0, depth_std_m: 27.0,
      time_since_contact_s: 16993.0, cruise_speed_mps: 1.0278, heading_deg: 54.9, heading_std_deg: 25.0}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-008
  seed: 200008
  tags: [caribbean, mid, neutral, auv]
  scenario:
    name: gen-200008
    description: 'Drawn by the scenario generator (generator) with seed 200008: caribbean, teos10 density,
      a dive to 567 m over 2583 m of water, 0.55 h since contact.'
    host_ship: {lat_deg: 11.4235, lon_deg: -75.8732}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.3, from_deg: 105.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.4, period_s: 7.3, toward_deg: 285.1, wavelength_m: null}
      - {height_m: 0.74, period_s: 9.5, toward_deg: 230.3, wavelength_m: null}
      current:
        speed_mps: 0.464
        toward_deg: 256.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.826, 0.686, 0.479, 0.194, 0.095, 0.081, 0.081, 0.081]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.663
      ingress_rate_m3ps: 0.000556
      ingress_limit_m3: 0.114
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3207.7, last_known_east_m: 3545.0, last_known_depth_m: 567.0, depth_std_m: 21.0,
      time_since_contact_s: 1975.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 31.5}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-009
  seed: 200009
  tags: [caribbean, mid, slope, long_contact, rov]
  scenario:
    name: gen-200009
    description: 'Drawn by the scenario generator (generator) with seed 200009: caribbean, teos10_xyz
      density, a dive to 133 m over 2964 m of water, 5.52 h since contact.'
    host_ship: {lat_deg: 21.9949, lon_deg: -71.7513}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.5, from_deg: 56.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.42, period_s: 3.0, toward_deg: 236.6, wavelength_m: null}
      - {height_m: 1.86, period_s: 8.1, toward_deg: 236.2, wavelength_m: null}
      current:
        speed_mps: 0.692
        toward_deg: 298.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.889, 0.792, 0.629, 0.325, 0.129, 0.055, 0.049, 0.049]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.573
      ingress_rate_m3ps: 0.012
      ingress_limit_m3: 0.706
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -23.0, last_known_east_m: 1857.1, last_known_depth_m: 133.0, depth_std_m: 12.0,
      time_since_contact_s: 19866.0, cruise_speed_mps: 1.0278, heading_deg: 6.4, heading_std_deg: 27.6}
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
    devices: []
    n_targets: 1
- id: test-010
  seed: 200010
  tags: [caribbean, mid, rov]
  scenario:
    name: gen-200010
    description: 'Drawn by the scenario generator (generator) with seed 200010: caribbean, teos10_xyz
      density, a dive to 579 m over 1700 m of water, 0.52 h since contact.'
    host_ship: {lat_deg: 13.0858, lon_deg: -70.3391}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.3, from_deg: 92.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.19, period_s: 6.9, toward_deg: 272.0, wavelength_m: null}
      - {height_m: 0.58, period_s: 12.7, toward_deg: 254.3, wavelength_m: null}
      current:
        speed_mps: 0.38
        toward_deg: 308.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.89, 0.795, 0.64, 0.366, 0.209, 0.16, 0.157, 0.157]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.624
      ingress_rate_m3ps: 0.00438
      ingress_limit_m3: 0.549
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1824.8, last_known_east_m: -2420.3, last_known_depth_m: 579.0, depth_std_m: 37.0,
      time_since_contact_s: 1886.0, cruise_speed_mps: 1.0278, heading_deg: 24.9, heading_std_deg: 33.3}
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
    devices: []
    n_targets: 1
- id: test-011
  seed: 200011
  tags: [caribbean, mid, neutral, long_contact, sonar]
  scenario:
    name: gen-200011
    description: 'Drawn by the scenario generator (generator) with seed 200011: caribbean, teos10_xyz
      density, a dive to 303 m over 2562 m of water, 2.12 h since contact.'
    host_ship: {lat_deg: 14.2613, lon_deg: -79.2022}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.6, from_deg: 59.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.54, period_s: 3.3, toward_deg: 239.7, wavelength_m: null}
      - {height_m: 0.58, period_s: 8.7, toward_deg: 228.3, wavelength_m: null}
      current:
        speed_mps: 0.461
        toward_deg: 256.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.87, 0.761, 0.591, 0.326, 0.207, 0.181, 0.181, 0.181]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.654
      ingress_rate_m3ps: 0.00087
      ingress_limit_m3: 0.079
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -602.4, last_known_east_m: -1157.9, last_known_depth_m: 303.0, depth_std_m: 24.0,
      time_since_contact_s: 7624.0, cruise_speed_mps: 1.0278, heading_deg: 348.9, heading_std_deg: 15.1}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-012
  seed: 200012
  tags: [caribbean, mid, auv]
  scenario:
    name: gen-200012
    description: 'Drawn by the scenario generator (generator) with seed 200012: caribbean, teos10 density,
      a dive to 108 m over 1736 m of water, 0.22 h since contact.'
    host_ship: {lat_deg: 15.339, lon_deg: -63.4329}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.4, from_deg: 83.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.01, period_s: 4.8, toward_deg: 263.9, wavelength_m: null}
      - {height_m: 1.83, period_s: 9.5, toward_deg: 267.5, wavelength_m: null}
      current:
        speed_mps: 0.705
        toward_deg: 258.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.891, 0.795, 0.633, 0.329, 0.128, 0.049, 0.042, 0.042]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.598
      ingress_rate_m3ps: 0.00252
      ingress_limit_m3: 0.381
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1951.2, last_known_east_m: 3941.0, last_known_depth_m: 108.0, depth_std_m: 18.0,
      time_since_contact_s: 784.0, cruise_speed_mps: 1.0278, heading_deg: 12.8, heading_std_deg: 10.6}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-013
  seed: 200013
  tags: [ionian, shallow, auv]
  scenario:
    name: gen-200013
    description: 'Drawn by the scenario generator (generator) with seed 200013: ionian, teos10_xyz density,
      a dive to 171 m over 513 m of water, 0.48 h since contact.'
    host_ship: {lat_deg: 40.368, lon_deg: 19.2239}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.5, from_deg: 160.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.23, period_s: 2.0, toward_deg: 340.5, wavelength_m: null}
      - {height_m: 1.21, period_s: 6.9, toward_deg: 210.2, wavelength_m: null}
      current:
        speed_mps: 0.397
        toward_deg: 16.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.704, 0.506, 0.285, 0.122, 0.106, 0.106, 0.106, 0.106]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.531
      ingress_rate_m3ps: 0.0107
      ingress_limit_m3: 0.698
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 32.0, last_known_east_m: -87.4, last_known_depth_m: 171.0, depth_std_m: 34.0,
      time_since_contact_s: 1726.0, cruise_speed_mps: 1.0278, heading_deg: 208.9, heading_std_deg: 41.0}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-014
  seed: 200014
  tags: [caribbean, mid, slope, rov]
  scenario:
    name: gen-200014
    description: 'Drawn by the scenario generator (generator) with seed 200014: caribbean, teos10 density,
      a dive to 408 m over 2800 m of water, 0.90 h since contact.'
    host_ship: {lat_deg: 19.1717, lon_deg: -68.5822}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.4, from_deg: 73.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.37, period_s: 5.7, toward_deg: 253.2, wavelength_m: null}
      - {height_m: 2.11, period_s: 7.1, toward_deg: 297.1, wavelength_m: null}
      current:
        speed_mps: 0.473
        toward_deg: 252.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.839, 0.705, 0.504, 0.209, 0.092, 0.072, 0.072, 0.072]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.658
      ingress_rate_m3ps: 0.0036
      ingress_limit_m3: 0.44
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2990.2, last_known_east_m: -2897.0, last_known_depth_m: 408.0, depth_std_m: 22.0,
      time_since_contact_s: 3245.0, cruise_speed_mps: 1.0278, heading_deg: 349.4, heading_std_deg: 25.8}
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
    devices: []
    n_targets: 1
- id: test-015
  seed: 200015
  tags: [caribbean, mid, slope, auv]
  scenario:
    name: gen-200015
    description: 'Drawn by the scenario generator (generator) with seed 200015: caribbean, teos10 density,
      a dive to 190 m over 2323 m of water, 0.86 h since contact.'
    host_ship: {lat_deg: 18.9231, lon_deg: -64.4522}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.9, from_deg: 58.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.88, period_s: 6.7, toward_deg: 238.1, wavelength_m: null}
      - {height_m: 2.32, period_s: 7.8, toward_deg: 278.7, wavelength_m: null}
      current:
        speed_mps: 0.893
        toward_deg: 285.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.912, 0.833, 0.701, 0.447, 0.274, 0.202, 0.195, 0.195]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.61
      ingress_rate_m3ps: 0.00107
      ingress_limit_m3: 0.478
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 52.0, last_known_east_m: 138.9, last_known_depth_m: 190.0, depth_std_m: 15.0,
      time_since_contact_s: 3100.0, cruise_speed_mps: 1.0278, heading_deg: 10.6, heading_std_deg: 24.9}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-016
  seed: 200016
  tags: [ionian, mid, long_contact, rov]
  scenario:
    name: gen-200016
    description: 'Drawn by the scenario generator (generator) with seed 200016: ionian, teos10 density,
      a dive to 967 m over 2616 m of water, 3.52 h since contact.'
    host_ship: {lat_deg: 37.6423, lon_deg: 17.439}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.3, from_deg: 144.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.99, period_s: 4.4, toward_deg: 324.5, wavelength_m: null}
      - {height_m: 1.23, period_s: 6.2, toward_deg: 242.9, wavelength_m: null}
      current:
        speed_mps: 0.391
        toward_deg: 232.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.81, 0.659, 0.44, 0.155, 0.065, 0.054, 0.054, 0.054]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.525
      ingress_rate_m3ps: 0.00158
      ingress_limit_m3: 0.939
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -635.3, last_known_east_m: -663.0, last_known_depth_m: 967.0, depth_std_m: 24.0,
      time_since_contact_s: 12661.0, cruise_speed_mps: 1.0278, heading_deg: 336.0, heading_std_deg: 32.4}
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
    devices: []
    n_targets: 1
- id: test-017
  seed: 200017
  tags: [ionian, shallow, rov]
  scenario:
    name: gen-200017
    description: 'Drawn by the scenario generator (generator) with seed 200017: ionian, teos10 density,
      a dive to 98 m over 575 m of water, 1.81 h since contact.'
    host_ship: {lat_deg: 39.6287, lon_deg: 17.066}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 13.6, from_deg: 69.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.11, period_s: 6.5, toward_deg: 249.3, wavelength_m: null}
      - {height_m: 0.93, period_s: 8.0, toward_deg: 103.7, wavelength_m: null}
      current:
        speed_mps: 0.191
        toward_deg: 0.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.763, 0.594, 0.388, 0.205, 0.179, 0.178, 0.178, 0.178]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.499
      ingress_rate_m3ps: 0.00337
      ingress_limit_m3: 0.818
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1018.0, last_known_east_m: 182.1, last_known_depth_m: 98.0, depth_std_m: 36.0,
      time_since_contact_s: 6524.0, cruise_speed_mps: 1.0278, heading_deg: 86.3, heading_std_deg: 38.8}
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
    devices: []
    n_targets: 1
- id: test-018
  seed: 200018
  tags: [ionian, shallow, rov]
  scenario:
    name: gen-200018
    description: 'Drawn by the scenario generator (generator) with seed 200018: ionian, teos10 density,
      a dive to 63 m over 587 m of water, 1.50 h since contact.'
    host_ship: {lat_deg: 39.575, lon_deg: 17.1473}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.4, from_deg: 76.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.57, period_s: 3.3, toward_deg: 256.7, wavelength_m: null}
      - {height_m: 0.69, period_s: 6.6, toward_deg: 125.3, wavelength_m: null}
      current:
        speed_mps: 0.052
        toward_deg: 154.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.802, 0.652, 0.45, 0.227, 0.176, 0.173, 0.173, 0.173]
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
      ingress_rate_m3ps: 0.00361
      ingress_limit_m3: 0.174
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2832.3, last_known_east_m: -4084.9, last_known_depth_m: 63.0, depth_std_m: 16.0,
      time_since_contact_s: 5400.0, cruise_speed_mps: 1.0278, heading_deg: 65.2, heading_std_deg: 28.8}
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
    devices: []
    n_targets: 1
- id: test-019
  seed: 200019
  tags: [caribbean, mid, slope, long_contact, rov]
  scenario:
    name: gen-200019
    description: 'Drawn by the scenario generator (generator) with seed 200019: caribbean, teos10 density,
      a dive to 554 m over 2027 m of water, 5.97 h since contact.'
    host_ship: {lat_deg: 17.6323, lon_deg: -65.9207}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.7, from_deg: 103.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.37, period_s: 7.1, toward_deg: 283.3, wavelength_m: null}
      - {height_m: 0.53, period_s: 8.3, toward_deg: 277.7, wavelength_m: null}
      current:
        speed_mps: 0.836
        toward_deg: 304.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.886, 0.786, 0.623, 0.333, 0.163, 0.109, 0.106, 0.106]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.599
      ingress_rate_m3ps: 0.0156
      ingress_limit_m3: 0.966
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1438.1, last_known_east_m: 385.9, last_known_depth_m: 554.0, depth_std_m: 39.0,
      time_since_contact_s: 21508.0, cruise_speed_mps: 1.0278, heading_deg: 190.9, heading_std_deg: 34.9}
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
    devices: []
    n_targets: 1
- id: test-020
  seed: 200020
  tags: [caribbean, deep, auv]
  scenario:
    name: gen-200020
    description: 'Drawn by the scenario generator (generator) with seed 200020: caribbean, teos10_xyz
      density, a dive to 57 m over 6624 m of water, 0.43 h since contact.'
    host_ship: {lat_deg: 18.8375, lon_deg: -60.7891}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.6, from_deg: 46.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.07, period_s: 7.2, toward_deg: 226.9, wavelength_m: null}
      - {height_m: 0.82, period_s: 9.3, toward_deg: 252.1, wavelength_m: null}
      current:
        speed_mps: 0.887
        toward_deg: 307.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.8, 0.645, 0.432, 0.182, 0.118, 0.113, 0.113, 0.113]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.595
      ingress_rate_m3ps: 0.000586
      ingress_limit_m3: 0.623
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1035.6, last_known_east_m: 2597.3, last_known_depth_m: 57.0, depth_std_m: 17.0,
      time_since_contact_s: 1537.0, cruise_speed_mps: 1.0278, heading_deg: 180.8, heading_std_deg: 25.8}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-021
  seed: 200021
  tags: [ionian, mid, sonar]
  scenario:
    name: gen-200021
    description: 'Drawn by the scenario generator (generator) with seed 200021: ionian, teos10 density,
      a dive to 99 m over 2875 m of water, 0.94 h since contact.'
    host_ship: {lat_deg: 37.0682, lon_deg: 20.5081}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.5, from_deg: 154.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.78, period_s: 3.9, toward_deg: 334.2, wavelength_m: null}
      - {height_m: 0.96, period_s: 6.0, toward_deg: 9.3, wavelength_m: null}
      current:
        speed_mps: 0.159
        toward_deg: 188.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.898, 0.809, 0.663, 0.398, 0.238, 0.185, 0.181, 0.181]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.586
      ingress_rate_m3ps: 0.00995
      ingress_limit_m3: 0.975
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -3097.3, last_known_east_m: 2438.2, last_known_depth_m: 99.0, depth_std_m: 33.0,
      time_since_contact_s: 3380.0, cruise_speed_mps: 1.0278, heading_deg: 50.1, heading_std_deg: 12.0}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-022
  seed: 200022
  tags: [ionian, deep, neutral, sonar]
  scenario:
    name: gen-200022
    description: 'Drawn by the scenario generator (generator) with seed 200022: ionian, teos10 density,
      a dive to 129 m over 3402 m of water, 0.71 h since contact.'
    host_ship: {lat_deg: 37.0707, lon_deg: 18.9545}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.2, from_deg: 191.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.42, period_s: 7.6, toward_deg: 11.2, wavelength_m: null}
      - {height_m: 0.02, period_s: 8.8, toward_deg: 201.7, wavelength_m: null}
      current:
        speed_mps: 0.11
        toward_deg: 61.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.778, 0.618, 0.418, 0.229, 0.198, 0.197, 0.197, 0.197]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.511
      ingress_rate_m3ps: 0.0182
      ingress_limit_m3: 0.16
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2619.9, last_known_east_m: -228.3, last_known_depth_m: 129.0, depth_std_m: 20.0,
      time_since_contact_s: 2568.0, cruise_speed_mps: 1.0278, heading_deg: 206.2, heading_std_deg: 19.0}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-023
  seed: 200023
  tags: [caribbean, deep, rov]
  scenario:
    name: gen-200023
    description: 'Drawn by the scenario generator (generator) with seed 200023: caribbean, teos10_xyz
      density, a dive to 516 m over 3914 m of water, 1.04 h since contact.'
    host_ship: {lat_deg: 15.2633, lon_deg: -69.1964}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.5, from_deg: 77.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.4, period_s: 2.9, toward_deg: 257.5, wavelength_m: null}
      - {height_m: 1.14, period_s: 9.1, toward_deg: 287.9, wavelength_m: null}
      current:
        speed_mps: 0.208
        toward_deg: 262.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.8, 0.648, 0.444, 0.217, 0.165, 0.162, 0.162, 0.162]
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
      ingress_rate_m3ps: 0.00123
      ingress_limit_m3: 0.514
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1285.6, last_known_east_m: 824.8, last_known_depth_m: 516.0, depth_std_m: 29.0,
      time_since_contact_s: 3751.0, cruise_speed_mps: 1.0278, heading_deg: 179.6, heading_std_deg: 15.9}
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
    devices: []
    n_targets: 1
- id: test-024
  seed: 200024
  tags: [caribbean, shallow, slope, rov]
  scenario:
    name: gen-200024
    description: 'Drawn by the scenario generator (generator) with seed 200024: caribbean, teos10 density,
      a dive to 94 m over 615 m of water, 0.20 h since contact.'
    host_ship: {lat_deg: 11.2526, lon_deg: -83.4846}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.8, from_deg: 66.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.01, period_s: 4.6, toward_deg: 246.2, wavelength_m: null}
      - {height_m: 1.29, period_s: 9.3, toward_deg: 267.8, wavelength_m: null}
      current:
        speed_mps: 0.482
        toward_deg: 293.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.942, 0.889, 0.791, 0.566, 0.344, 0.172, 0.115, 0.111]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.601
      ingress_rate_m3ps: 0.000858
      ingress_limit_m3: 0.572
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1423.6, last_known_east_m: 1689.9, last_known_depth_m: 94.0, depth_std_m: 23.0,
      time_since_contact_s: 702.0, cruise_speed_mps: 1.0278, heading_deg: 350.5, heading_std_deg: 36.3}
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
    devices: []
    n_targets: 1
- id: test-025
  seed: 200025
  tags: [ionian, deep, rov]
  scenario:
    name: gen-200025
    description: 'Drawn by the scenario generator (generator) with seed 200025: ionian, paper density,
      a dive to 930 m over 3088 m of water, 0.17 h since contact.'
    host_ship: {lat_deg: 37.6931, lon_deg: 18.545}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.9, from_deg: 170.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.16, period_s: 5.0, toward_deg: 350.7, wavelength_m: null}
      - {height_m: 0.72, period_s: 5.5, toward_deg: 118.3, wavelength_m: null}
      current:
        speed_mps: 0.163
        toward_deg: 1.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.8, 0.652, 0.461, 0.267, 0.231, 0.229, 0.229, 0.229]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.661
      ingress_rate_m3ps: 0.00115
      ingress_limit_m3: 0.29
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2540.5, last_known_east_m: 1043.2, last_known_depth_m: 930.0, depth_std_m: 33.0,
      time_since_contact_s: 621.0, cruise_speed_mps: 1.0278, heading_deg: 305.9, heading_std_deg: 30.8}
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
    devices: []
    n_targets: 1
- id: test-026
  seed: 200026
  tags: [ionian, mid, rov]
  scenario:
    name: gen-200026
    description: 'Drawn by the scenario generator (generator) with seed 200026: ionian, teos10_xyz density,
      a dive to 638 m over 1925 m of water, 0.13 h since contact.'
    host_ship: {lat_deg: 38.3902, lon_deg: 17.5104}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.2, from_deg: 16.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.52, period_s: 3.3, toward_deg: 196.5, wavelength_m: null}
      - {height_m: 0.25, period_s: 8.9, toward_deg: 82.1, wavelength_m: null}
      current:
        speed_mps: 0.053
        toward_deg: 297.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.873, 0.763, 0.585, 0.277, 0.107, 0.057, 0.055, 0.055]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.548
      ingress_rate_m3ps: 0.00398
      ingress_limit_m3: 0.548
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 4805.6, last_known_east_m: -714.5, last_known_depth_m: 638.0, depth_std_m: 34.0,
      time_since_contact_s: 464.0, cruise_speed_mps: 1.0278, heading_deg: 244.2, heading_std_deg: 29.6}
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
    devices: []
    n_targets: 1
- id: test-027
  seed: 200027
  tags: [caribbean, deep, long_contact, rov]
  scenario:
    name: gen-200027
    description: 'Drawn by the scenario generator (generator) with seed 200027: caribbean, teos10 density,
      a dive to 131 m over 5197 m of water, 2.40 h since contact.'
    host_ship: {lat_deg: 19.8515, lon_deg: -61.4993}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.4, from_deg: 45.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.68, period_s: 3.9, toward_deg: 225.3, wavelength_m: null}
      - {height_m: 1.28, period_s: 12.5, toward_deg: 224.3, wavelength_m: null}
      current:
        speed_mps: 0.718
        toward_deg: 281.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.924, 0.854, 0.73, 0.462, 0.229, 0.083, 0.051, 0.05]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.652
      ingress_rate_m3ps: 0.00135
      ingress_limit_m3: 0.834
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2532.3, last_known_east_m: 2587.7, last_known_depth_m: 131.0, depth_std_m: 16.0,
      time_since_contact_s: 8640.0, cruise_speed_mps: 1.0278, heading_deg: 54.6, heading_std_deg: 26.4}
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
    devices: []
    n_targets: 1
- id: test-028
  seed: 200028
  tags: [caribbean, mid, rov]
  scenario:
    name: gen-200028
    description: 'Drawn by the scenario generator (generator) with seed 200028: caribbean, teos10 density,
      a dive to 178 m over 1752 m of water, 1.03 h since contact.'
    host_ship: {lat_deg: 11.207, lon_deg: -83.0962}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.8, from_deg: 98.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.75, period_s: 4.3, toward_deg: 278.1, wavelength_m: null}
      - {height_m: 2.42, period_s: 10.8, toward_deg: 230.6, wavelength_m: null}
      current:
        speed_mps: 0.682
        toward_deg: 282.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.767, 0.599, 0.394, 0.206, 0.177, 0.176, 0.176, 0.176]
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
      ingress_rate_m3ps: 0.00112
      ingress_limit_m3: 0.654
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -605.9, last_known_east_m: -680.8, last_known_depth_m: 178.0, depth_std_m: 31.0,
      time_since_contact_s: 3707.0, cruise_speed_mps: 1.0278, heading_deg: 266.1, heading_std_deg: 30.5}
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
    devices: []
    n_targets: 1
- id: test-029
  seed: 200029
  tags: [caribbean, mid, sonar]
  scenario:
    name: gen-200029
    description: 'Drawn by the scenario generator (generator) with seed 200029: caribbean, teos10_xyz
      density, a dive to 719 m over 2483 m of water, 0.16 h since contact.'
    host_ship: {lat_deg: 12.6765, lon_deg: -73.0464}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.9, from_deg: 58.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.89, period_s: 6.1, toward_deg: 238.4, wavelength_m: null}
      - {height_m: 1.78, period_s: 12.2, toward_deg: 258.1, wavelength_m: null}
      current:
        speed_mps: 0.974
        toward_deg: 275.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.913, 0.835, 0.704, 0.449, 0.27, 0.194, 0.185, 0.185]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.568
      ingress_rate_m3ps: 0.00288
      ingress_limit_m3: 0.443
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 76.4, last_known_east_m: -1694.7, last_known_depth_m: 719.0, depth_std_m: 36.0,
      time_since_contact_s: 587.0, cruise_speed_mps: 1.0278, heading_deg: 235.9, heading_std_deg: 29.0}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-030
  seed: 200030
  tags: [ionian, mid, rov]
  scenario:
    name: gen-200030
    description: 'Drawn by the scenario generator (generator) with seed 200030: ionian, paper density,
      a dive to 806 m over 1346 m of water, 0.45 h since contact.'
    host_ship: {lat_deg: 39.071, lon_deg: 18.7224}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 13.9, from_deg: 42.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.96, period_s: 6.1, toward_deg: 222.2, wavelength_m: null}
      - {height_m: 1.09, period_s: 8.9, toward_deg: 13.6, wavelength_m: null}
      current:
        speed_mps: 0.252
        toward_deg: 194.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.845, 0.72, 0.538, 0.292, 0.209, 0.198, 0.198, 0.198]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.638
      ingress_rate_m3ps: 0.00758
      ingress_limit_m3: 0.285
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -334.9, last_known_east_m: 1385.9, last_known_depth_m: 806.0, depth_std_m: 33.0,
      time_since_contact_s: 1623.0, cruise_speed_mps: 1.0278, heading_deg: 350.3, heading_std_deg: 14.3}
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
    devices: []
    n_targets: 1
- id: test-031
  seed: 200031
  tags: [ionian, mid, rov]
  scenario:
    name: gen-200031
    description: 'Drawn by the scenario generator (generator) with seed 200031: ionian, paper density,
      a dive to 67 m over 2229 m of water, 0.44 h since contact.'
    host_ship: {lat_deg: 37.4376, lon_deg: 15.837}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 3.7, from_deg: 107.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.14, period_s: 1.6, toward_deg: 287.6, wavelength_m: null}
      - {height_m: 1.36, period_s: 7.3, toward_deg: 208.3, wavelength_m: null}
      current:
        speed_mps: 0.32
        toward_deg: 247.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.89, 0.795, 0.646, 0.399, 0.273, 0.242, 0.24, 0.24]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.651
      ingress_rate_m3ps: 0.00526
      ingress_limit_m3: 0.628
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 4315.9, last_known_east_m: 572.2, last_known_depth_m: 67.0, depth_std_m: 37.0,
      time_since_contact_s: 1578.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 20.7}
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
    devices: []
    n_targets: 1
- id: test-032
  seed: 200032
  tags: [ionian, mid, neutral, long_contact, rov]
  scenario:
    name: gen-200032
    description: 'Drawn by the scenario generator (generator) with seed 200032: ionian, teos10 density,
      a dive to 107 m over 1562 m of water, 2.31 h since contact.'
    host_ship: {lat_deg: 37.7459, lon_deg: 15.6971}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.1, from_deg: 253.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.9, period_s: 4.4, toward_deg: 73.7, wavelength_m: null}
      - {height_m: 0.65, period_s: 8.4, toward_deg: 312.7, wavelength_m: null}
      current:
        speed_mps: 0.301
        toward_deg: 267.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.875, 0.768, 0.6, 0.327, 0.193, 0.162, 0.16, 0.16]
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
      ingress_rate_m3ps: 0.00611
      ingress_limit_m3: 0.073
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1.0, last_known_east_m: -172.4, last_known_depth_m: 107.0, depth_std_m: 13.0,
      time_since_contact_s: 8308.0, cruise_speed_mps: 1.0278, heading_deg: 181.1, heading_std_deg: 35.6}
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
    devices: []
    n_targets: 1
- id: test-033
  seed: 200033
  tags: [ionian, mid, long_contact, auv]
  scenario:
    name: gen-200033
    description: 'Drawn by the scenario generator (generator) with seed 200033: ionian, paper density,
      a dive to 500 m over 2594 m of water, 4.44 h since contact.'
    host_ship: {lat_deg: 38.1401, lon_deg: 17.7933}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 1.1, from_deg: 1.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.01, period_s: 0.5, toward_deg: 181.1, wavelength_m: null}
      - {height_m: 1.02, period_s: 5.8, toward_deg: 302.5, wavelength_m: null}
      current:
        speed_mps: 0.086
        toward_deg: 213.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.802, 0.648, 0.437, 0.189, 0.125, 0.12, 0.12, 0.12]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.578
      ingress_rate_m3ps: 0.00633
      ingress_limit_m3: 0.37
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1945.5, last_known_east_m: -1246.4, last_known_depth_m: 500.0, depth_std_m: 24.0,
      time_since_contact_s: 15985.0, cruise_speed_mps: 1.0278, heading_deg: 297.5, heading_std_deg: 25.3}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-034
  seed: 200034
  tags: [caribbean, mid, slope, rov]
  scenario:
    name: gen-200034
    description: 'Drawn by the scenario generator (generator) with seed 200034: caribbean, teos10_xyz
      density, a dive to 87 m over 2236 m of water, 0.40 h since contact.'
    host_ship: {lat_deg: 13.1457, lon_deg: -63.8498}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.0, from_deg: 75.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.73, period_s: 4.2, toward_deg: 255.3, wavelength_m: null}
      - {height_m: 2.1, period_s: 12.0, toward_deg: 256.5, wavelength_m: null}
      current:
        speed_mps: 0.745
        toward_deg: 290.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.923, 0.852, 0.728, 0.464, 0.241, 0.11, 0.083, 0.082]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.637
      ingress_rate_m3ps: 0.000993
      ingress_limit_m3: 0.472
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 153.0, last_known_east_m: -1336.8, last_known_depth_m: 87.0, depth_std_m: 10.0,
      time_since_contact_s: 1426.0, cruise_speed_mps: 1.0278, heading_deg: 166.4, heading_std_deg: 21.7}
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
    devices: []
    n_targets: 1
- id: test-035
  seed: 200035
  tags: [caribbean, deep, rov]
  scenario:
    name: gen-200035
    description: 'Drawn by the scenario generator (generator) with seed 200035: caribbean, teos10 density,
      a dive to 656 m over 3997 m of water, 1.11 h since contact.'
    host_ship: {lat_deg: 13.8138, lon_deg: -74.9454}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.7, from_deg: 46.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.35, period_s: 2.8, toward_deg: 226.8, wavelength_m: null}
      - {height_m: 1.22, period_s: 11.1, toward_deg: 292.8, wavelength_m: null}
      current:
        speed_mps: 0.952
        toward_deg: 293.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.909, 0.826, 0.683, 0.391, 0.166, 0.052, 0.034, 0.034]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.579
      ingress_rate_m3ps: 0.00588
      ingress_limit_m3: 0.386
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -827.1, last_known_east_m: -1364.6, last_known_depth_m: 656.0, depth_std_m: 26.0,
      time_since_contact_s: 4000.0, cruise_speed_mps: 1.0278, heading_deg: 36.5, heading_std_deg: 19.2}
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
    devices: []
    n_targets: 1
- id: test-036
  seed: 200036
  tags: [caribbean, deep, neutral, auv]
  scenario:
    name: gen-200036
    description: 'Drawn by the scenario generator (generator) with seed 200036: caribbean, teos10 density,
      a dive to 394 m over 5634 m of water, 1.09 h since contact.'
    host_ship: {lat_deg: 17.5529, lon_deg: -60.4069}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.5, from_deg: 106.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.8, period_s: 6.1, toward_deg: 286.9, wavelength_m: null}
      - {height_m: 2.44, period_s: 7.7, toward_deg: 281.1, wavelength_m: null}
      current:
        speed_mps: 0.489
        toward_deg: 257.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.765, 0.593, 0.378, 0.17, 0.136, 0.134, 0.134, 0.134]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.597
      ingress_rate_m3ps: 0.00809
      ingress_limit_m3: 0.301
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2698.1, last_known_east_m: -4071.2, last_known_depth_m: 394.0, depth_std_m: 24.0,
      time_since_contact_s: 3937.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 33.5}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-037
  seed: 200037
  tags: [ionian, shallow, neutral, sonar]
  scenario:
    name: gen-200037
    description: 'Drawn by the scenario generator (generator) with seed 200037: ionian, teos10_xyz density,
      a dive to 466 m over 712 m of water, 0.13 h since contact.'
    host_ship: {lat_deg: 38.7991, lon_deg: 16.9258}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.8, from_deg: 178.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.66, period_s: 3.6, toward_deg: 358.3, wavelength_m: null}
      - {height_m: 0.71, period_s: 5.1, toward_deg: 184.3, wavelength_m: null}
      current:
        speed_mps: 0.189
        toward_deg: 0.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.78, 0.623, 0.43, 0.256, 0.23, 0.229, 0.229, 0.229]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.561
      ingress_rate_m3ps: 0.0104
      ingress_limit_m3: 0.085
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 844.1, last_known_east_m: -437.6, last_known_depth_m: 466.0, depth_std_m: 12.0,
      time_since_contact_s: 474.0, cruise_speed_mps: 1.0278, heading_deg: 201.2, heading_std_deg: 21.4}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-038
  seed: 200038
  tags: [caribbean, deep, slope, neutral, sonar]
  scenario:
    name: gen-200038
    description: 'Drawn by the scenario generator (generator) with seed 200038: caribbean, teos10 density,
      a dive to 172 m over 3567 m of water, 0.68 h since contact.'
    host_ship: {lat_deg: 16.7176, lon_deg: -85.9455}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.9, from_deg: 98.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.37, period_s: 2.8, toward_deg: 278.4, wavelength_m: null}
      - {height_m: 0.95, period_s: 10.1, toward_deg: 250.3, wavelength_m: null}
      current:
        speed_mps: 0.944
        toward_deg: 297.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.868, 0.756, 0.583, 0.31, 0.185, 0.158, 0.157, 0.157]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.615
      ingress_rate_m3ps: 0.00264
      ingress_limit_m3: 0.065
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 349.2, last_known_east_m: 3194.5, last_known_depth_m: 172.0, depth_std_m: 19.0,
      time_since_contact_s: 2440.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 19.5}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-039
  seed: 200039
  tags: [ionian, deep, neutral, sonar]
  scenario:
    name: gen-200039
    description: 'Drawn by the scenario generator (generator) with seed 200039: ionian, teos10_xyz density,
      a dive to 220 m over 3245 m of water, 0.09 h since contact.'
    host_ship: {lat_deg: 37.7303, lon_deg: 18.7814}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.7, from_deg: 319.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.67, period_s: 3.8, toward_deg: 139.8, wavelength_m: null}
      - {height_m: 1.27, period_s: 8.5, toward_deg: 1.0, wavelength_m: null}
      current:
        speed_mps: 0.247
        toward_deg: 19.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.766, 0.595, 0.377, 0.162, 0.125, 0.123, 0.123, 0.123]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.582
      ingress_rate_m3ps: 0.014
      ingress_limit_m3: 0.101
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1884.5, last_known_east_m: 2135.5, last_known_depth_m: 220.0, depth_std_m: 34.0,
      time_since_contact_s: 324.0, cruise_speed_mps: 1.0278, heading_deg: 258.5, heading_std_deg: 11.1}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-040
  seed: 200040
  tags: [caribbean, mid, slope, neutral, long_contact, rov]
  scenario:
    name: gen-200040
    description: 'Drawn by the scenario generator (generator) with seed 200040: caribbean, teos10_xyz
      density, a dive to 246 m over 1902 m of water, 3.97 h since contact.'
    host_ship: {lat_deg: 18.9185, lon_deg: -64.4029}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.9, from_deg: 76.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.82, period_s: 6.3, toward_deg: 256.1, wavelength_m: null}
      - {height_m: 1.95, period_s: 10.1, toward_deg: 228.1, wavelength_m: null}
      current:
        speed_mps: 0.888
        toward_deg: 246.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.866, 0.751, 0.569, 0.269, 0.118, 0.08, 0.078, 0.078]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.611
      ingress_rate_m3ps: 0.00194
      ingress_limit_m3: 0.116
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1537.6, last_known_east_m: 1324.0, last_known_depth_m: 246.0, depth_std_m: 17.0,
      time_since_contact_s: 14299.0, cruise_speed_mps: 1.0278, heading_deg: 222.8, heading_std_deg: 33.2}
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
    devices: []
    n_targets: 1
- id: test-041
  seed: 200041
  tags: [caribbean, deep, rov]
  scenario:
    name: gen-200041
    description: 'Drawn by the scenario generator (generator) with seed 200041: caribbean, teos10_xyz
      density, a dive to 573 m over 3547 m of water, 0.10 h since contact.'
    host_ship: {lat_deg: 15.9206, lon_deg: -71.5747}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.1, from_deg: 100.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.48, period_s: 3.3, toward_deg: 280.8, wavelength_m: null}
      - {height_m: 2.0, period_s: 9.8, toward_deg: 267.1, wavelength_m: null}
      current:
        speed_mps: 0.891
        toward_deg: 245.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.898, 0.808, 0.656, 0.364, 0.166, 0.086, 0.077, 0.077]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.64
      ingress_rate_m3ps: 0.00365
      ingress_limit_m3: 0.409
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 34.8, last_known_east_m: -80.1, last_known_depth_m: 573.0, depth_std_m: 37.0,
      time_since_contact_s: 366.0, cruise_speed_mps: 1.0278, heading_deg: 248.3, heading_std_deg: 20.7}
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
    devices: []
    n_targets: 1
- id: test-042
  seed: 200042
  tags: [ionian, mid, slope, sonar]
  scenario:
    name: gen-200042
    description: 'Drawn by the scenario generator (generator) with seed 200042: ionian, paper density,
      a dive to 135 m over 1241 m of water, 1.73 h since contact.'
    host_ship: {lat_deg: 37.8147, lon_deg: 16.026}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.1, from_deg: 115.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.34, period_s: 7.4, toward_deg: 295.4, wavelength_m: null}
      - {height_m: 0.78, period_s: 7.6, toward_deg: 117.2, wavelength_m: null}
      current:
        speed_mps: 0.367
        toward_deg: 207.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.85, 0.729, 0.553, 0.317, 0.239, 0.229, 0.229, 0.229]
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
      ingress_rate_m3ps: 0.00642
      ingress_limit_m3: 0.178
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1830.9, last_known_east_m: -238.6, last_known_depth_m: 135.0, depth_std_m: 21.0,
      time_since_contact_s: 6210.0, cruise_speed_mps: 1.0278, heading_deg: 144.6, heading_std_deg: 38.5}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-043
  seed: 200043
  tags: [ionian, deep, long_contact, sonar]
  scenario:
    name: gen-200043
    description: 'Drawn by the scenario generator (generator) with seed 200043: ionian, teos10 density,
      a dive to 200 m over 4106 m of water, 2.41 h since contact.'
    host_ship: {lat_deg: 36.4946, lon_deg: 21.2964}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.8, from_deg: 308.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.44, period_s: 3.0, toward_deg: 128.2, wavelength_m: null}
      - {height_m: 0.97, period_s: 5.3, toward_deg: 239.9, wavelength_m: null}
      current:
        speed_mps: 0.065
        toward_deg: 248.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.911, 0.833, 0.701, 0.449, 0.28, 0.212, 0.205, 0.205]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.531
      ingress_rate_m3ps: 0.000533
      ingress_limit_m3: 0.472
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -4995.2, last_known_east_m: -77.5, last_known_depth_m: 200.0, depth_std_m: 17.0,
      time_since_contact_s: 8660.0, cruise_speed_mps: 1.0278, heading_deg: 247.9, heading_std_deg: 42.4}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-044
  seed: 200044
  tags: [caribbean, shallow, auv]
  scenario:
    name: gen-200044
    description: 'Drawn by the scenario generator (generator) with seed 200044: caribbean, teos10 density,
      a dive to 102 m over 381 m of water, 0.59 h since contact.'
    host_ship: {lat_deg: 18.4156, lon_deg: -67.8302}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.3, from_deg: 53.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.83, period_s: 4.3, toward_deg: 233.6, wavelength_m: null}
      - {height_m: 2.37, period_s: 7.7, toward_deg: 291.4, wavelength_m: null}
      current:
        speed_mps: 0.854
        toward_deg: 261.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.935, 0.874, 0.766, 0.524, 0.301, 0.147, 0.105, 0.103]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.585
      ingress_rate_m3ps: 0.00126
      ingress_limit_m3: 0.205
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 567.1, last_known_east_m: -904.2, last_known_depth_m: 102.0, depth_std_m: 19.0,
      time_since_contact_s: 2124.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 28.5}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-045
  seed: 200045
  tags: [ionian, deep, sonar]
  scenario:
    name: gen-200045
    description: 'Drawn by the scenario generator (generator) with seed 200045: ionian, paper density,
      a dive to 140 m over 3204 m of water, 0.11 h since contact.'
    host_ship: {lat_deg: 36.5546, lon_deg: 19.3086}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 2.4, from_deg: 1.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.06, period_s: 1.1, toward_deg: 181.3, wavelength_m: null}
      - {height_m: 0.06, period_s: 6.1, toward_deg: 283.1, wavelength_m: null}
      current:
        speed_mps: 0.238
        toward_deg: 320.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.823, 0.681, 0.474, 0.197, 0.105, 0.094, 0.094, 0.094]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.594
      ingress_rate_m3ps: 0.000519
      ingress_limit_m3: 0.832
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -108.9, last_known_east_m: -1624.5, last_known_depth_m: 140.0, depth_std_m: 21.0,
      time_since_contact_s: 383.0, cruise_speed_mps: 1.0278, heading_deg: 333.0, heading_std_deg: 11.4}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-046
  seed: 200046
  tags: [caribbean, mid, neutral, long_contact, sonar]
  scenario:
    name: gen-200046
    description: 'Drawn by the scenario generator (generator) with seed 200046: caribbean, teos10 density,
      a dive to 490 m over 1644 m of water, 3.83 h since contact.'
    host_ship: {lat_deg: 12.2442, lon_deg: -61.0415}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.2, from_deg: 90.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.87, period_s: 4.6, toward_deg: 270.9, wavelength_m: null}
      - {height_m: 1.66, period_s: 7.4, toward_deg: 257.0, wavelength_m: null}
      current:
        speed_mps: 0.2
        toward_deg: 255.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.893, 0.798, 0.643, 0.359, 0.186, 0.126, 0.121, 0.121]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.593
      ingress_rate_m3ps: 0.00188
      ingress_limit_m3: 0.103
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1926.2, last_known_east_m: 1123.7, last_known_depth_m: 490.0, depth_std_m: 34.0,
      time_since_contact_s: 13787.0, cruise_speed_mps: 1.0278, heading_deg: 73.0, heading_std_deg: 42.9}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-047
  seed: 200047
  tags: [ionian, mid, auv]
  scenario:
    name: gen-200047
    description: 'Drawn by the scenario generator (generator) with seed 200047: ionian, paper density,
      a dive to 187 m over 2774 m of water, 1.68 h since contact.'
    host_ship: {lat_deg: 37.8467, lon_deg: 18.123}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 3.8, from_deg: 215.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.29, period_s: 2.6, toward_deg: 35.1, wavelength_m: null}
      - {height_m: 1.15, period_s: 8.7, toward_deg: 242.5, wavelength_m: null}
      current:
        speed_mps: 0.245
        toward_deg: 120.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.726, 0.549, 0.359, 0.231, 0.221, 0.221, 0.221, 0.221]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.611
      ingress_rate_m3ps: 0.00341
      ingress_limit_m3: 0.853
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -3635.6, last_known_east_m: -2422.4, last_known_depth_m: 187.0, depth_std_m: 32.0,
      time_since_contact_s: 6039.0, cruise_speed_mps: 1.0278, heading_deg: 16.6, heading_std_deg: 35.3}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-048
  seed: 200048
  tags: [caribbean, deep, neutral, sonar]
  scenario:
    name: gen-200048
    description: 'Drawn by the scenario generator (generator) with seed 200048: caribbean, teos10_xyz
      density, a dive to 775 m over 3367 m of water, 0.08 h since contact.'
    host_ship: {lat_deg: 15.1972, lon_deg: -72.2878}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.1, from_deg: 96.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.92, period_s: 4.6, toward_deg: 276.3, wavelength_m: null}
      - {height_m: 1.06, period_s: 9.1, toward_deg: 258.4, wavelength_m: null}
      current:
        speed_mps: 0.216
        toward_deg: 264.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.766, 0.59, 0.359, 0.113, 0.062, 0.059, 0.059, 0.059]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.65
      ingress_rate_m3ps: 0.000829
      ingress_limit_m3: 0.192
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2881.8, last_known_east_m: 1039.8, last_known_depth_m: 775.0, depth_std_m: 13.0,
      time_since_contact_s: 304.0, cruise_speed_mps: 1.0278, heading_deg: 272.1, heading_std_deg: 17.6}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-049
  seed: 200049
  tags: [caribbean, mid, neutral, auv]
  scenario:
    name: gen-200049
    description: 'Drawn by the scenario generator (generator) with seed 200049: caribbean, teos10 density,
      a dive to 58 m over 2855 m of water, 1.53 h since contact.'
    host_ship: {lat_deg: 14.4915, lon_deg: -61.7586}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.2, from_deg: 59.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.67, period_s: 3.9, toward_deg: 239.1, wavelength_m: null}
      - {height_m: 1.61, period_s: 8.7, toward_deg: 284.9, wavelength_m: null}
      current:
        speed_mps: 0.65
        toward_deg: 286.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.929, 0.863, 0.747, 0.495, 0.276, 0.141, 0.11, 0.109]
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
      ingress_rate_m3ps: 0.00154
      ingress_limit_m3: 0.262
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1400.8, last_known_east_m: 1864.3, last_known_depth_m: 58.0, depth_std_m: 26.0,
      time_since_contact_s: 5503.0, cruise_speed_mps: 1.0278, heading_deg: 112.3, heading_std_deg: 26.0}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-050
  seed: 200050
  tags: [ionian, deep, auv]
  scenario:
    name: gen-200050
    description: 'Drawn by the scenario generator (generator) with seed 200050: ionian, teos10_xyz density,
      a dive to 486 m over 3558 m of water, 0.10 h since contact.'
    host_ship: {lat_deg: 36.3063, lon_deg: 18.9356}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.2, from_deg: 29.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.5, period_s: 5.5, toward_deg: 209.3, wavelength_m: null}
      - {height_m: 0.53, period_s: 6.7, toward_deg: 304.1, wavelength_m: null}
      current:
        speed_mps: 0.093
        toward_deg: 48.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.849, 0.727, 0.55, 0.308, 0.227, 0.216, 0.216, 0.216]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.532
      ingress_rate_m3ps: 0.00472
      ingress_limit_m3: 0.95
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -651.9, last_known_east_m: 670.9, last_known_depth_m: 486.0, depth_std_m: 22.0,
      time_since_contact_s: 356.0, cruise_speed_mps: 1.0278, heading_deg: 41.2, heading_std_deg: 16.8}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-051
  seed: 200051
  tags: [ionian, mid, slope, long_contact, auv]
  scenario:
    name: gen-200051
    description: 'Drawn by the scenario generator (generator) with seed 200051: ionian, teos10_xyz density,
      a dive to 259 m over 1819 m of water, 2.17 h since contact.'
    host_ship: {lat_deg: 37.8617, lon_deg: 20.268}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.0, from_deg: 157.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.37, period_s: 5.4, toward_deg: 337.6, wavelength_m: null}
      - {height_m: 0.69, period_s: 6.4, toward_deg: 84.9, wavelength_m: null}
      current:
        speed_mps: 0.276
        toward_deg: 69.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.839, 0.71, 0.521, 0.267, 0.182, 0.171, 0.171, 0.171]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.5
      ingress_rate_m3ps: 0.00122
      ingress_limit_m3: 0.755
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1611.1, last_known_east_m: -422.6, last_known_depth_m: 259.0, depth_std_m: 37.0,
      time_since_contact_s: 7825.0, cruise_speed_mps: 1.0278, heading_deg: 297.0, heading_std_deg: 18.3}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-052
  seed: 200052
  tags: [caribbean, deep, neutral, auv]
  scenario:
    name: gen-200052
    description: 'Drawn by the scenario generator (generator) with seed 200052: caribbean, teos10_xyz
      density, a dive to 611 m over 3460 m of water, 0.20 h since contact.'
    host_ship: {lat_deg: 10.8072, lon_deg: -79.2223}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.8, from_deg: 106.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.49, period_s: 3.4, toward_deg: 286.8, wavelength_m: null}
      - {height_m: 1.99, period_s: 12.6, toward_deg: 259.3, wavelength_m: null}
      current:
        speed_mps: 0.764
        toward_deg: 242.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.845, 0.719, 0.532, 0.268, 0.171, 0.157, 0.157, 0.157]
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
      ingress_rate_m3ps: 0.00083
      ingress_limit_m3: 0.106
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1757.6, last_known_east_m: 3297.6, last_known_depth_m: 611.0, depth_std_m: 33.0,
      time_since_contact_s: 703.0, cruise_speed_mps: 1.0278, heading_deg: 179.1, heading_std_deg: 43.8}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-053
  seed: 200053
  tags: [ionian, deep, neutral, auv]
  scenario:
    name: gen-200053
    description: 'Drawn by the scenario generator (generator) with seed 200053: ionian, teos10 density,
      a dive to 261 m over 3363 m of water, 1.84 h since contact.'
    host_ship: {lat_deg: 36.6049, lon_deg: 17.4158}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.7, from_deg: 1.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.83, period_s: 4.4, toward_deg: 181.7, wavelength_m: null}
      - {height_m: 0.01, period_s: 5.4, toward_deg: 118.3, wavelength_m: null}
      current:
        speed_mps: 0.246
        toward_deg: 285.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.816, 0.675, 0.485, 0.269, 0.219, 0.215, 0.215, 0.215]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.579
      ingress_rate_m3ps: 0.000669
      ingress_limit_m3: 0.173
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3239.1, last_known_east_m: -466.5, last_known_depth_m: 261.0, depth_std_m: 39.0,
      time_since_contact_s: 6608.0, cruise_speed_mps: 1.0278, heading_deg: 58.4, heading_std_deg: 40.9}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-054
  seed: 200054
  tags: [ionian, shallow, rov]
  scenario:
    name: gen-200054
    description: 'Drawn by the scenario generator (generator) with seed 200054: ionian, paper density,
      a dive to 53 m over 995 m of water, 0.15 h since contact.'
    host_ship: {lat_deg: 39.248, lon_deg: 19.0833}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.1, from_deg: 202.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.47, period_s: 3.1, toward_deg: 22.6, wavelength_m: null}
      - {height_m: 0.5, period_s: 7.6, toward_deg: 64.7, wavelength_m: null}
      current:
        speed_mps: 0.178
        toward_deg: 292.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.701, 0.517, 0.334, 0.23, 0.224, 0.224, 0.224, 0.224]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.656
      ingress_rate_m3ps: 0.00157
      ingress_limit_m3: 0.923
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -36.4, last_known_east_m: -294.7, last_known_depth_m: 53.0, depth_std_m: 11.0,
      time_since_contact_s: 547.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 27.8}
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
    devices: []
    n_targets: 1
- id: test-055
  seed: 200055
  tags: [caribbean, deep, rov]
  scenario:
    name: gen-200055
    description: 'Drawn by the scenario generator (generator) with seed 200055: caribbean, teos10_xyz
      density, a dive to 148 m over 5673 m of water, 1.31 h since contact.'
    host_ship: {lat_deg: 22.7619, lon_deg: -63.9154}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.3, from_deg: 85.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.16, period_s: 7.2, toward_deg: 265.9, wavelength_m: null}
      - {height_m: 1.17, period_s: 7.5, toward_deg: 268.1, wavelength_m: null}
      current:
        speed_mps: 0.522
        toward_deg: 278.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.93, 0.866, 0.754, 0.516, 0.319, 0.207, 0.185, 0.184]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.598
      ingress_rate_m3ps: 0.016
      ingress_limit_m3: 0.858
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 201.0, last_known_east_m: -479.8, last_known_depth_m: 148.0, depth_std_m: 19.0,
      time_since_contact_s: 4720.0, cruise_speed_mps: 1.0278, heading_deg: 157.7, heading_std_deg: 16.7}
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
    devices: []
    n_targets: 1
- id: test-056
  seed: 200056
  tags: [ionian, deep, auv]
  scenario:
    name: gen-200056
    description: 'Drawn by the scenario generator (generator) with seed 200056: ionian, teos10_xyz density,
      a dive to 257 m over 3551 m of water, 0.16 h since contact.'
    host_ship: {lat_deg: 36.4611, lon_deg: 18.9206}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.6, from_deg: 272.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.3, period_s: 5.1, toward_deg: 92.6, wavelength_m: null}
      - {height_m: 1.05, period_s: 6.9, toward_deg: 15.7, wavelength_m: null}
      current:
        speed_mps: 0.279
        toward_deg: 214.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.909, 0.828, 0.69, 0.422, 0.234, 0.153, 0.144, 0.144]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.55
      ingress_rate_m3ps: 0.00744
      ingress_limit_m3: 0.619
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -3078.0, last_known_east_m: 1338.3, last_known_depth_m: 257.0, depth_std_m: 16.0,
      time_since_contact_s: 568.0, cruise_speed_mps: 1.0278, heading_deg: 155.6, heading_std_deg: 30.1}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-057
  seed: 200057
  tags: [caribbean, deep, neutral, rov]
  scenario:
    name: gen-200057
    description: 'Drawn by the scenario generator (generator) with seed 200057: caribbean, teos10 density,
      a dive to 61 m over 4059 m of water, 1.89 h since contact.'
    host_ship: {lat_deg: 22.3607, lon_deg: -71.7347}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.8, from_deg: 86.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.0, period_s: 7.0, toward_deg: 266.4, wavelength_m: null}
      - {height_m: 2.42, period_s: 11.3, toward_deg: 258.0, wavelength_m: null}
      current:
        speed_mps: 0.867
        toward_deg: 264.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.923, 0.853, 0.73, 0.474, 0.266, 0.15, 0.13, 0.129]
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
      ingress_rate_m3ps: 0.00128
      ingress_limit_m3: 0.312
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2433.3, last_known_east_m: 826.0, last_known_depth_m: 61.0, depth_std_m: 38.0,
      time_since_contact_s: 6815.0, cruise_speed_mps: 1.0278, heading_deg: 104.9, heading_std_deg: 12.9}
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
    devices: []
    n_targets: 1
- id: test-058
  seed: 200058
  tags: [caribbean, deep, neutral, rov]
  scenario:
    name: gen-200058
    description: 'Drawn by the scenario generator (generator) with seed 200058: caribbean, teos10_xyz
      density, a dive to 597 m over 3987 m of water, 0.52 h since contact.'
    host_ship: {lat_deg: 13.4039, lon_deg: -77.1877}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.2, from_deg: 62.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.45, period_s: 7.6, toward_deg: 242.3, wavelength_m: null}
      - {height_m: 0.68, period_s: 7.6, toward_deg: 220.1, wavelength_m: null}
      current:
        speed_mps: 0.401
        toward_deg: 253.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.912, 0.832, 0.696, 0.424, 0.222, 0.126, 0.112, 0.112]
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
      ingress_rate_m3ps: 0.00244
      ingress_limit_m3: 0.216
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1039.3, last_known_east_m: 771.8, last_known_depth_m: 597.0, depth_std_m: 31.0,
      time_since_contact_s: 1862.0, cruise_speed_mps: 1.0278, heading_deg: 15.5, heading_std_deg: 11.7}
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
    devices: []
    n_targets: 1
- id: test-059
  seed: 200059
  tags: [caribbean, mid, long_contact, sonar]
  scenario:
    name: gen-200059
    description: 'Drawn by the scenario generator (generator) with seed 200059: caribbean, teos10_xyz
      density, a dive to 68 m over 2404 m of water, 5.83 h since contact.'
    host_ship: {lat_deg: 19.766, lon_deg: -80.6848}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.2, from_deg: 91.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.34, period_s: 2.8, toward_deg: 271.3, wavelength_m: null}
      - {height_m: 0.54, period_s: 10.7, toward_deg: 265.7, wavelength_m: null}
      current:
        speed_mps: 0.875
        toward_deg: 250.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.761, 0.582, 0.348, 0.104, 0.055, 0.052, 0.052, 0.052]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.637
      ingress_rate_m3ps: 0.0119
      ingress_limit_m3: 0.619
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1886.8, last_known_east_m: -95.8, last_known_depth_m: 68.0, depth_std_m: 17.0,
      time_since_contact_s: 20995.0, cruise_speed_mps: 1.0278, heading_deg: 25.3, heading_std_deg: 22.8}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-060
  seed: 200060
  tags: [caribbean, mid, auv]
  scenario:
    name: gen-200060
    description: 'Drawn by the scenario generator (generator) with seed 200060: caribbean, teos10_xyz
      density, a dive to 352 m over 1267 m of water, 0.17 h since contact.'
    host_ship: {lat_deg: 22.314, lon_deg: -85.9554}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.0, from_deg: 87.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.09, period_s: 7.1, toward_deg: 267.2, wavelength_m: null}
      - {height_m: 1.1, period_s: 13.0, toward_deg: 224.6, wavelength_m: null}
      current:
        speed_mps: 0.237
        toward_deg: 298.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.912, 0.833, 0.697, 0.426, 0.224, 0.129, 0.116, 0.116]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.655
      ingress_rate_m3ps: 0.0186
      ingress_limit_m3: 0.408
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1.2, last_known_east_m: -0.7, last_known_depth_m: 352.0, depth_std_m: 10.0,
      time_since_contact_s: 622.0, cruise_speed_mps: 1.0278, heading_deg: 131.0, heading_std_deg: 32.8}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-061
  seed: 200061
  tags: [caribbean, mid, rov]
  scenario:
    name: gen-200061
    description: 'Drawn by the scenario generator (generator) with seed 200061: caribbean, teos10_xyz
      density, a dive to 365 m over 1102 m of water, 1.81 h since contact.'
    host_ship: {lat_deg: 11.4899, lon_deg: -65.7256}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.0, from_deg: 87.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.5, period_s: 3.5, toward_deg: 267.1, wavelength_m: null}
      - {height_m: 1.78, period_s: 11.7, toward_deg: 283.8, wavelength_m: null}
      current:
        speed_mps: 0.23
        toward_deg: 261.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.858, 0.74, 0.56, 0.291, 0.18, 0.159, 0.159, 0.159]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.615
      ingress_rate_m3ps: 0.00189
      ingress_limit_m3: 0.431
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1066.3, last_known_east_m: 1279.7, last_known_depth_m: 365.0, depth_std_m: 31.0,
      time_since_contact_s: 6508.0, cruise_speed_mps: 1.0278, heading_deg: 140.2, heading_std_deg: 30.9}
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
    devices: []
    n_targets: 1
- id: test-062
  seed: 200062
  tags: [ionian, mid, sonar]
  scenario:
    name: gen-200062
    description: 'Drawn by the scenario generator (generator) with seed 200062: ionian, teos10 density,
      a dive to 317 m over 2601 m of water, 0.47 h since contact.'
    host_ship: {lat_deg: 38.5099, lon_deg: 18.2311}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.8, from_deg: 346.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.4, period_s: 5.5, toward_deg: 166.5, wavelength_m: null}
      - {height_m: 0.2, period_s: 7.0, toward_deg: 236.3, wavelength_m: null}
      current:
        speed_mps: 0.131
        toward_deg: 185.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.855, 0.735, 0.554, 0.292, 0.189, 0.172, 0.172, 0.172]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.499
      ingress_rate_m3ps: 0.00196
      ingress_limit_m3: 0.994
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1091.3, last_known_east_m: -4463.6, last_known_depth_m: 317.0, depth_std_m: 16.0,
      time_since_contact_s: 1705.0, cruise_speed_mps: 1.0278, heading_deg: 228.1, heading_std_deg: 16.3}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-063
  seed: 200063
  tags: [ionian, shallow, long_contact, sonar]
  scenario:
    name: gen-200063
    description: 'Drawn by the scenario generator (generator) with seed 200063: ionian, teos10_xyz density,
      a dive to 100 m over 581 m of water, 5.11 h since contact.'
    host_ship: {lat_deg: 38.4327, lon_deg: 16.731}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.6, from_deg: 133.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.55, period_s: 3.1, toward_deg: 313.5, wavelength_m: null}
      - {height_m: 0.14, period_s: 6.1, toward_deg: 46.4, wavelength_m: null}
      current:
        speed_mps: 0.222
        toward_deg: 12.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.922, 0.851, 0.732, 0.496, 0.327, 0.251, 0.241, 0.241]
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
      ingress_rate_m3ps: 0.00134
      ingress_limit_m3: 0.611
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 810.5, last_known_east_m: 4120.9, last_known_depth_m: 100.0, depth_std_m: 16.0,
      time_since_contact_s: 18409.0, cruise_speed_mps: 1.0278, heading_deg: 46.7, heading_std_deg: 20.1}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-064
  seed: 200064
  tags: [caribbean, shallow, slope, long_contact, auv]
  scenario:
    name: gen-200064
    description: 'Drawn by the scenario generator (generator) with seed 200064: caribbean, teos10_xyz
      density, a dive to 64 m over 531 m of water, 3.11 h since contact.'
    host_ship: {lat_deg: 9.2787, lon_deg: -81.9364}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.0, from_deg: 79.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.27, period_s: 2.5, toward_deg: 259.0, wavelength_m: null}
      - {height_m: 0.89, period_s: 10.4, toward_deg: 260.9, wavelength_m: null}
      current:
        speed_mps: 0.852
        toward_deg: 281.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.913, 0.835, 0.701, 0.433, 0.232, 0.135, 0.122, 0.122]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.614
      ingress_rate_m3ps: 0.00169
      ingress_limit_m3: 0.766
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2398.2, last_known_east_m: -943.8, last_known_depth_m: 64.0, depth_std_m: 19.0,
      time_since_contact_s: 11179.0, cruise_speed_mps: 1.0278, heading_deg: 83.9, heading_std_deg: 11.9}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-065
  seed: 200065
  tags: [ionian, mid, sonar]
  scenario:
    name: gen-200065
    description: 'Drawn by the scenario generator (generator) with seed 200065: ionian, teos10 density,
      a dive to 57 m over 2623 m of water, 0.32 h since contact.'
    host_ship: {lat_deg: 38.1137, lon_deg: 18.115}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.7, from_deg: 158.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.04, period_s: 4.9, toward_deg: 338.9, wavelength_m: null}
      - {height_m: 0.53, period_s: 8.7, toward_deg: 147.1, wavelength_m: null}
      current:
        speed_mps: 0.352
        toward_deg: 309.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.916, 0.841, 0.712, 0.452, 0.259, 0.166, 0.153, 0.152]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.57
      ingress_rate_m3ps: 0.00238
      ingress_limit_m3: 0.689
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2690.6, last_known_east_m: 2634.8, last_known_depth_m: 57.0, depth_std_m: 14.0,
      time_since_contact_s: 1156.0, cruise_speed_mps: 1.0278, heading_deg: 135.0, heading_std_deg: 28.8}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-066
  seed: 200066
  tags: [ionian, deep, sonar]
  scenario:
    name: gen-200066
    description: 'Drawn by the scenario generator (generator) with seed 200066: ionian, teos10_xyz density,
      a dive to 567 m over 3604 m of water, 0.13 h since contact.'
    host_ship: {lat_deg: 36.8012, lon_deg: 18.4435}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.0, from_deg: 134.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.33, period_s: 2.6, toward_deg: 314.9, wavelength_m: null}
      - {height_m: 1.24, period_s: 8.1, toward_deg: 86.0, wavelength_m: null}
      current:
        speed_mps: 0.153
        toward_deg: 311.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.818, 0.678, 0.489, 0.276, 0.225, 0.221, 0.221, 0.221]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.543
      ingress_rate_m3ps: 0.00473
      ingress_limit_m3: 0.622
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 549.1, last_known_east_m: -607.9, last_known_depth_m: 567.0, depth_std_m: 37.0,
      time_since_contact_s: 460.0, cruise_speed_mps: 1.0278, heading_deg: 188.8, heading_std_deg: 36.8}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-067
  seed: 200067
  tags: [ionian, shallow, rov]
  scenario:
    name: gen-200067
    description: 'Drawn by the scenario generator (generator) with seed 200067: ionian, paper density,
      a dive to 122 m over 649 m of water, 0.24 h since contact.'
    host_ship: {lat_deg: 39.8495, lon_deg: 18.8836}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.7, from_deg: 342.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.95, period_s: 4.4, toward_deg: 162.2, wavelength_m: null}
      - {height_m: 0.28, period_s: 6.1, toward_deg: 268.6, wavelength_m: null}
      current:
        speed_mps: 0.338
        toward_deg: 247.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.845, 0.719, 0.53, 0.26, 0.159, 0.143, 0.143, 0.143]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.62
      ingress_rate_m3ps: 0.00853
      ingress_limit_m3: 0.929
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2190.9, last_known_east_m: -2665.7, last_known_depth_m: 122.0, depth_std_m: 12.0,
      time_since_contact_s: 849.0, cruise_speed_mps: 1.0278, heading_deg: 336.7, heading_std_deg: 16.7}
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
    devices: []
    n_targets: 1
- id: test-068
  seed: 200068
  tags: [caribbean, deep, neutral, auv]
  scenario:
    name: gen-200068
    description: 'Drawn by the scenario generator (generator) with seed 200068: caribbean, teos10 density,
      a dive to 308 m over 4197 m of water, 0.83 h since contact.'
    host_ship: {lat_deg: 18.1493, lon_deg: -86.559}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.9, from_deg: 51.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.26, period_s: 5.5, toward_deg: 231.3, wavelength_m: null}
      - {height_m: 2.05, period_s: 7.9, toward_deg: 255.6, wavelength_m: null}
      current:
        speed_mps: 0.27
        toward_deg: 279.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.802, 0.648, 0.433, 0.173, 0.103, 0.097, 0.097, 0.097]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.661
      ingress_rate_m3ps: 0.00389
      ingress_limit_m3: 0.28
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -3450.3, last_known_east_m: 735.4, last_known_depth_m: 308.0, depth_std_m: 32.0,
      time_since_contact_s: 3002.0, cruise_speed_mps: 1.0278, heading_deg: 81.4, heading_std_deg: 15.1}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-069
  seed: 200069
  tags: [caribbean, deep, sonar]
  scenario:
    name: gen-200069
    description: 'Drawn by the scenario generator (generator) with seed 200069: caribbean, teos10 density,
      a dive to 449 m over 4408 m of water, 1.97 h since contact.'
    host_ship: {lat_deg: 20.8761, lon_deg: -84.8944}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.2, from_deg: 83.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.53, period_s: 7.6, toward_deg: 263.5, wavelength_m: null}
      - {height_m: 0.56, period_s: 7.3, toward_deg: 235.4, wavelength_m: null}
      current:
        speed_mps: 0.711
        toward_deg: 278.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.829, 0.689, 0.484, 0.198, 0.096, 0.082, 0.082, 0.082]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.617
      ingress_rate_m3ps: 0.000679
      ingress_limit_m3: 0.488
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -161.0, last_known_east_m: 3398.8, last_known_depth_m: 449.0, depth_std_m: 38.0,
      time_since_contact_s: 7075.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 24.3}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-070
  seed: 200070
  tags: [caribbean, deep, long_contact, rov]
  scenario:
    name: gen-200070
    description: 'Drawn by the scenario generator (generator) with seed 200070: caribbean, teos10_xyz
      density, a dive to 464 m over 5427 m of water, 3.65 h since contact.'
    host_ship: {lat_deg: 20.1739, lon_deg: -61.0697}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.3, from_deg: 108.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.36, period_s: 5.5, toward_deg: 288.8, wavelength_m: null}
      - {height_m: 2.33, period_s: 12.5, toward_deg: 250.6, wavelength_m: null}
      current:
        speed_mps: 0.738
        toward_deg: 284.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.834, 0.697, 0.491, 0.19, 0.071, 0.051, 0.05, 0.05]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.592
      ingress_rate_m3ps: 0.00761
      ingress_limit_m3: 0.675
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -16.5, last_known_east_m: -16.3, last_known_depth_m: 464.0, depth_std_m: 31.0,
      time_since_contact_s: 13156.0, cruise_speed_mps: 1.0278, heading_deg: 302.2, heading_std_deg: 45.0}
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
    devices: []
    n_targets: 1
- id: test-071
  seed: 200071
  tags: [ionian, deep, long_contact, auv]
  scenario:
    name: gen-200071
    description: 'Drawn by the scenario generator (generator) with seed 200071: ionian, teos10_xyz density,
      a dive to 383 m over 3079 m of water, 3.41 h since contact.'
    host_ship: {lat_deg: 37.6868, lon_deg: 18.515}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.7, from_deg: 184.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.43, period_s: 2.7, toward_deg: 4.9, wavelength_m: null}
      - {height_m: 0.02, period_s: 8.4, toward_deg: 305.0, wavelength_m: null}
      current:
        speed_mps: 0.228
        toward_deg: 121.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.893, 0.801, 0.65, 0.386, 0.236, 0.19, 0.187, 0.187]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.587
      ingress_rate_m3ps: 0.00329
      ingress_limit_m3: 0.641
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -159.8, last_known_east_m: 1153.4, last_known_depth_m: 383.0, depth_std_m: 34.0,
      time_since_contact_s: 12286.0, cruise_speed_mps: 1.0278, heading_deg: 279.9, heading_std_deg: 36.5}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-072
  seed: 200072
  tags: [ionian, shallow, auv]
  scenario:
    name: gen-200072
    description: 'Drawn by the scenario generator (generator) with seed 200072: ionian, teos10 density,
      a dive to 53 m over 467 m of water, 0.83 h since contact.'
    host_ship: {lat_deg: 39.6017, lon_deg: 18.2014}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.4, from_deg: 92.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.44, period_s: 7.5, toward_deg: 272.8, wavelength_m: null}
      - {height_m: 0.64, period_s: 6.5, toward_deg: 179.6, wavelength_m: null}
      current:
        speed_mps: 0.209
        toward_deg: 162.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.662, 0.449, 0.229, 0.094, 0.085, 0.085, 0.085, 0.085]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.586
      ingress_rate_m3ps: 0.000961
      ingress_limit_m3: 0.676
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 658.6, last_known_east_m: 1332.3, last_known_depth_m: 53.0, depth_std_m: 27.0,
      time_since_contact_s: 2997.0, cruise_speed_mps: 1.0278, heading_deg: 41.0, heading_std_deg: 14.4}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-073
  seed: 200073
  tags: [ionian, mid, slope, sonar]
  scenario:
    name: gen-200073
    description: 'Drawn by the scenario generator (generator) with seed 200073: ionian, paper density,
      a dive to 164 m over 1460 m of water, 0.13 h since contact.'
    host_ship: {lat_deg: 37.6171, lon_deg: 15.3702}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 3.9, from_deg: 8.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.26, period_s: 2.5, toward_deg: 188.0, wavelength_m: null}
      - {height_m: 0.05, period_s: 8.0, toward_deg: 310.1, wavelength_m: null}
      current:
        speed_mps: 0.063
        toward_deg: 40.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.809, 0.665, 0.473, 0.262, 0.216, 0.213, 0.213, 0.213]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.582
      ingress_rate_m3ps: 0.00114
      ingress_limit_m3: 0.461
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1318.1, last_known_east_m: 1372.8, last_known_depth_m: 164.0, depth_std_m: 36.0,
      time_since_contact_s: 483.0, cruise_speed_mps: 1.0278, heading_deg: 332.4, heading_std_deg: 16.3}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-074
  seed: 200074
  tags: [caribbean, deep, neutral, long_contact, rov]
  scenario:
    name: gen-200074
    description: 'Drawn by the scenario generator (generator) with seed 200074: caribbean, teos10 density,
      a dive to 70 m over 4662 m of water, 5.13 h since contact.'
    host_ship: {lat_deg: 14.8176, lon_deg: -67.7711}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.1, from_deg: 60.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.17, period_s: 4.8, toward_deg: 240.9, wavelength_m: null}
      - {height_m: 0.98, period_s: 9.1, toward_deg: 220.3, wavelength_m: null}
      current:
        speed_mps: 0.216
        toward_deg: 284.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.818, 0.672, 0.463, 0.189, 0.102, 0.092, 0.092, 0.092]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.601
      ingress_rate_m3ps: 0.0104
      ingress_limit_m3: 0.21
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2674.0, last_known_east_m: -257.7, last_known_depth_m: 70.0, depth_std_m: 23.0,
      time_since_contact_s: 18479.0, cruise_speed_mps: 1.0278, heading_deg: 55.6, heading_std_deg: 39.4}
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
    devices: []
    n_targets: 1
- id: test-075
  seed: 200075
  tags: [caribbean, mid, long_contact, auv]
  scenario:
    name: gen-200075
    description: 'Drawn by the scenario generator (generator) with seed 200075: caribbean, teos10_xyz
      density, a dive to 574 m over 2664 m of water, 4.18 h since contact.'
    host_ship: {lat_deg: 12.552, lon_deg: -73.4091}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.6, from_deg: 47.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.43, period_s: 3.0, toward_deg: 227.6, wavelength_m: null}
      - {height_m: 1.69, period_s: 12.4, toward_deg: 255.0, wavelength_m: null}
      current:
        speed_mps: 0.544
        toward_deg: 247.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.905, 0.819, 0.675, 0.392, 0.192, 0.104, 0.093, 0.093]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.589
      ingress_rate_m3ps: 0.00518
      ingress_limit_m3: 0.462
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -138.1, last_known_east_m: -211.0, last_known_depth_m: 574.0, depth_std_m: 23.0,
      time_since_contact_s: 15037.0, cruise_speed_mps: 1.0278, heading_deg: 56.9, heading_std_deg: 30.9}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-076
  seed: 200076
  tags: [ionian, mid, sonar]
  scenario:
    name: gen-200076
    description: 'Drawn by the scenario generator (generator) with seed 200076: ionian, teos10 density,
      a dive to 813 m over 2451 m of water, 0.27 h since contact.'
    host_ship: {lat_deg: 37.0311, lon_deg: 20.7346}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.5, from_deg: 30.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.83, period_s: 4.4, toward_deg: 210.7, wavelength_m: null}
      - {height_m: 0.42, period_s: 7.3, toward_deg: 220.3, wavelength_m: null}
      current:
        speed_mps: 0.081
        toward_deg: 135.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.762, 0.597, 0.402, 0.242, 0.222, 0.222, 0.222, 0.222]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.541
      ingress_rate_m3ps: 0.00714
      ingress_limit_m3: 0.483
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1239.2, last_known_east_m: -2461.9, last_known_depth_m: 813.0, depth_std_m: 19.0,
      time_since_contact_s: 956.0, cruise_speed_mps: 1.0278, heading_deg: 265.4, heading_std_deg: 13.1}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-077
  seed: 200077
  tags: [caribbean, deep, neutral, long_contact, sonar]
  scenario:
    name: gen-200077
    description: 'Drawn by the scenario generator (generator) with seed 200077: caribbean, teos10 density,
      a dive to 444 m over 4025 m of water, 2.32 h since contact.'
    host_ship: {lat_deg: 18.2887, lon_deg: -82.8312}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.2, from_deg: 60.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.46, period_s: 3.1, toward_deg: 240.8, wavelength_m: null}
      - {height_m: 0.7, period_s: 10.5, toward_deg: 268.6, wavelength_m: null}
      current:
        speed_mps: 0.909
        toward_deg: 260.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.885, 0.785, 0.622, 0.329, 0.157, 0.101, 0.097, 0.097]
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
      ingress_rate_m3ps: 0.00118
      ingress_limit_m3: 0.231
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 652.4, last_known_east_m: -2261.7, last_known_depth_m: 444.0, depth_std_m: 16.0,
      time_since_contact_s: 8341.0, cruise_speed_mps: 1.0278, heading_deg: 153.6, heading_std_deg: 41.2}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-078
  seed: 200078
  tags: [ionian, mid, sonar]
  scenario:
    name: gen-200078
    description: 'Drawn by the scenario generator (generator) with seed 200078: ionian, paper density,
      a dive to 52 m over 1805 m of water, 0.23 h since contact.'
    host_ship: {lat_deg: 37.8416, lon_deg: 16.5045}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.3, from_deg: 7.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.08, period_s: 5.1, toward_deg: 187.7, wavelength_m: null}
      - {height_m: 0.2, period_s: 7.0, toward_deg: 343.8, wavelength_m: null}
      current:
        speed_mps: 0.346
        toward_deg: 202.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.873, 0.766, 0.599, 0.334, 0.21, 0.182, 0.181, 0.181]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.659
      ingress_rate_m3ps: 0.0017
      ingress_limit_m3: 0.821
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -355.6, last_known_east_m: -440.8, last_known_depth_m: 52.0, depth_std_m: 34.0,
      time_since_contact_s: 812.0, cruise_speed_mps: 1.0278, heading_deg: 104.6, heading_std_deg: 42.0}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-079
  seed: 200079
  tags: [ionian, deep, auv]
  scenario:
    name: gen-200079
    description: 'Drawn by the scenario generator (generator) with seed 200079: ionian, paper density,
      a dive to 166 m over 3489 m of water, 1.42 h since contact.'
    host_ship: {lat_deg: 36.3717, lon_deg: 17.6638}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.5, from_deg: 46.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.94, period_s: 4.4, toward_deg: 226.8, wavelength_m: null}
      - {height_m: 1.26, period_s: 7.0, toward_deg: 304.3, wavelength_m: null}
      current:
        speed_mps: 0.186
        toward_deg: 313.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.801, 0.652, 0.46, 0.262, 0.224, 0.222, 0.222, 0.222]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.612
      ingress_rate_m3ps: 0.00421
      ingress_limit_m3: 0.475
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 243.0, last_known_east_m: -1281.2, last_known_depth_m: 166.0, depth_std_m: 13.0,
      time_since_contact_s: 5115.0, cruise_speed_mps: 1.0278, heading_deg: 100.7, heading_std_deg: 39.7}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-080
  seed: 200080
  tags: [ionian, mid, sonar]
  scenario:
    name: gen-200080
    description: 'Drawn by the scenario generator (generator) with seed 200080: ionian, teos10 density,
      a dive to 847 m over 2018 m of water, 0.40 h since contact.'
    host_ship: {lat_deg: 39.2931, lon_deg: 17.9798}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.5, from_deg: 198.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.68, period_s: 3.7, toward_deg: 18.3, wavelength_m: null}
      - {height_m: 0.81, period_s: 6.3, toward_deg: 147.2, wavelength_m: null}
      current:
        speed_mps: 0.136
        toward_deg: 310.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.72, 0.53, 0.311, 0.141, 0.122, 0.122, 0.122, 0.122]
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
      ingress_rate_m3ps: 0.000713
      ingress_limit_m3: 0.434
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 503.6, last_known_east_m: -3041.6, last_known_depth_m: 847.0, depth_std_m: 24.0,
      time_since_contact_s: 1443.0, cruise_speed_mps: 1.0278, heading_deg: 251.7, heading_std_deg: 19.7}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-081
  seed: 200081
  tags: [ionian, deep, neutral, long_contact, rov]
  scenario:
    name: gen-200081
    description: 'Drawn by the scenario generator (generator) with seed 200081: ionian, teos10 density,
      a dive to 136 m over 3583 m of water, 4.41 h since contact.'
    host_ship: {lat_deg: 37.0174, lon_deg: 18.2865}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 13.0, from_deg: 215.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.72, period_s: 7.8, toward_deg: 35.0, wavelength_m: null}
      - {height_m: 0.29, period_s: 5.9, toward_deg: 312.4, wavelength_m: null}
      current:
        speed_mps: 0.272
        toward_deg: 328.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.915, 0.838, 0.707, 0.446, 0.254, 0.165, 0.153, 0.153]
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
      ingress_rate_m3ps: 0.00186
      ingress_limit_m3: 0.164
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3491.1, last_known_east_m: 1918.1, last_known_depth_m: 136.0, depth_std_m: 21.0,
      time_since_contact_s: 15891.0, cruise_speed_mps: 1.0278, heading_deg: 201.3, heading_std_deg: 36.4}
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
    devices: []
    n_targets: 1
- id: test-082
  seed: 200083
  tags: [ionian, deep, long_contact, sonar]
  scenario:
    name: gen-200083
    description: 'Drawn by the scenario generator (generator) with seed 200083: ionian, teos10 density,
      a dive to 80 m over 3216 m of water, 2.99 h since contact.'
    host_ship: {lat_deg: 36.8158, lon_deg: 16.5745}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.4, from_deg: 29.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.49, period_s: 7.5, toward_deg: 209.7, wavelength_m: null}
      - {height_m: 0.29, period_s: 7.7, toward_deg: 265.8, wavelength_m: null}
      current:
        speed_mps: 0.345
        toward_deg: 143.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.889, 0.791, 0.629, 0.326, 0.133, 0.062, 0.056, 0.056]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.58
      ingress_rate_m3ps: 0.00864
      ingress_limit_m3: 0.702
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -35.6, last_known_east_m: 4520.8, last_known_depth_m: 80.0, depth_std_m: 11.0,
      time_since_contact_s: 10749.0, cruise_speed_mps: 1.0278, heading_deg: 290.2, heading_std_deg: 40.5}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-083
  seed: 200086
  tags: [ionian, mid, long_contact, sonar]
  scenario:
    name: gen-200086
    description: 'Drawn by the scenario generator (generator) with seed 200086: ionian, paper density,
      a dive to 176 m over 1184 m of water, 3.83 h since contact.'
    host_ship: {lat_deg: 39.0309, lon_deg: 19.1259}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.8, from_deg: 329.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.82, period_s: 3.7, toward_deg: 149.3, wavelength_m: null}
      - {height_m: 0.77, period_s: 5.5, toward_deg: 306.0, wavelength_m: null}
      current:
        speed_mps: 0.171
        toward_deg: 183.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.909, 0.827, 0.687, 0.408, 0.201, 0.105, 0.092, 0.091]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.637
      ingress_rate_m3ps: 0.000735
      ingress_limit_m3: 0.421
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1175.1, last_known_east_m: -4856.2, last_known_depth_m: 176.0, depth_std_m: 32.0,
      time_since_contact_s: 13777.0, cruise_speed_mps: 1.0278, heading_deg: 78.5, heading_std_deg: 24.6}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-084
  seed: 200088
  tags: [ionian, deep, rov]
  scenario:
    name: gen-200088
    description: 'Drawn by the scenario generator (generator) with seed 200088: ionian, teos10 density,
      a dive to 797 m over 3473 m of water, 0.89 h since contact.'
    host_ship: {lat_deg: 36.3806, lon_deg: 17.6183}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 3.1, from_deg: 202.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.14, period_s: 1.7, toward_deg: 22.2, wavelength_m: null}
      - {height_m: 1.37, period_s: 8.7, toward_deg: 119.5, wavelength_m: null}
      current:
        speed_mps: 0.148
        toward_deg: 215.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.685, 0.484, 0.271, 0.133, 0.123, 0.123, 0.123, 0.123]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.563
      ingress_rate_m3ps: 0.0021
      ingress_limit_m3: 0.402
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1010.1, last_known_east_m: 2606.3, last_known_depth_m: 797.0, depth_std_m: 34.0,
      time_since_contact_s: 3216.0, cruise_speed_mps: 1.0278, heading_deg: 345.6, heading_std_deg: 41.8}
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
    devices: []
    n_targets: 1
- id: test-085
  seed: 200091
  tags: [caribbean, shallow, sonar]
  scenario:
    name: gen-200091
    description: 'Drawn by the scenario generator (generator) with seed 200091: caribbean, teos10_xyz
      density, a dive to 98 m over 746 m of water, 1.99 h since contact.'
    host_ship: {lat_deg: 17.0109, lon_deg: -80.1566}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.6, from_deg: 58.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.39, period_s: 5.3, toward_deg: 238.7, wavelength_m: null}
      - {height_m: 1.1, period_s: 8.3, toward_deg: 264.4, wavelength_m: null}
      current:
        speed_mps: 0.39
        toward_deg: 287.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.906, 0.822, 0.68, 0.409, 0.226, 0.151, 0.143, 0.143]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.593
      ingress_rate_m3ps: 0.0153
      ingress_limit_m3: 0.158
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 487.1, last_known_east_m: -3654.5, last_known_depth_m: 98.0, depth_std_m: 38.0,
      time_since_contact_s: 7170.0, cruise_speed_mps: 1.0278, heading_deg: 284.3, heading_std_deg: 31.0}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-086
  seed: 200092
  tags: [caribbean, shallow, sonar]
  scenario:
    name: gen-200092
    description: 'Drawn by the scenario generator (generator) with seed 200092: caribbean, teos10 density,
      a dive to 196 m over 446 m of water, 0.13 h since contact.'
    host_ship: {lat_deg: 16.4906, lon_deg: -80.2535}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.4, from_deg: 107.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.51, period_s: 6.1, toward_deg: 287.0, wavelength_m: null}
      - {height_m: 0.64, period_s: 11.2, toward_deg: 238.0, wavelength_m: null}
      current:
        speed_mps: 0.673
        toward_deg: 253.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.818, 0.67, 0.454, 0.157, 0.055, 0.041, 0.041, 0.041]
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
      ingress_rate_m3ps: 0.00563
      ingress_limit_m3: 0.718
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2287.2, last_known_east_m: 2477.4, last_known_depth_m: 196.0, depth_std_m: 34.0,
      time_since_contact_s: 452.0, cruise_speed_mps: 1.0278, heading_deg: 147.1, heading_std_deg: 34.9}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-087
  seed: 200099
  tags: [caribbean, shallow, auv]
  scenario:
    name: gen-200099
    description: 'Drawn by the scenario generator (generator) with seed 200099: caribbean, teos10 density,
      a dive to 196 m over 577 m of water, 1.10 h since contact.'
    host_ship: {lat_deg: 11.3084, lon_deg: -74.7287}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.2, from_deg: 89.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.94, period_s: 8.4, toward_deg: 269.1, wavelength_m: null}
      - {height_m: 1.03, period_s: 9.0, toward_deg: 230.3, wavelength_m: null}
      current:
        speed_mps: 0.914
        toward_deg: 251.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.83, 0.692, 0.489, 0.208, 0.108, 0.094, 0.094, 0.094]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.616
      ingress_rate_m3ps: 0.0105
      ingress_limit_m3: 0.311
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2887.9, last_known_east_m: -1502.0, last_known_depth_m: 196.0, depth_std_m: 14.0,
      time_since_contact_s: 3964.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 12.3}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-088
  seed: 200102
  tags: [ionian, mid, neutral, sonar]
  scenario:
    name: gen-200102
    description: 'Drawn by the scenario generator (generator) with seed 200102: ionian, teos10_xyz density,
      a dive to 311 m over 1802 m of water, 1.45 h since contact.'
    host_ship: {lat_deg: 38.7963, lon_deg: 15.3954}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.4, from_deg: 328.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.33, period_s: 2.4, toward_deg: 148.4, wavelength_m: null}
      - {height_m: 0.11, period_s: 8.3, toward_deg: 21.7, wavelength_m: null}
      current:
        speed_mps: 0.247
        toward_deg: 186.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.852, 0.731, 0.549, 0.29, 0.191, 0.175, 0.175, 0.175]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.57
      ingress_rate_m3ps: 0.00742
      ingress_limit_m3: 0.075
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -306.4, last_known_east_m: -76.1, last_known_depth_m: 311.0, depth_std_m: 16.0,
      time_since_contact_s: 5212.0, cruise_speed_mps: 1.0278, heading_deg: 337.6, heading_std_deg: 30.7}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-089
  seed: 200109
  tags: [caribbean, shallow, long_contact, rov]
  scenario:
    name: gen-200109
    description: 'Drawn by the scenario generator (generator) with seed 200109: caribbean, teos10_xyz
      density, a dive to 106 m over 216 m of water, 3.65 h since contact.'
    host_ship: {lat_deg: 11.1864, lon_deg: -83.551}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.4, from_deg: 72.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.74, period_s: 6.4, toward_deg: 252.1, wavelength_m: null}
      - {height_m: 2.48, period_s: 8.4, toward_deg: 292.0, wavelength_m: null}
      current:
        speed_mps: 0.2
        toward_deg: 278.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.94, 0.885, 0.785, 0.559, 0.344, 0.188, 0.142, 0.139]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.626
      ingress_rate_m3ps: 0.0123
      ingress_limit_m3: 0.137
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -436.0, last_known_east_m: -3186.8, last_known_depth_m: 106.0, depth_std_m: 15.0,
      time_since_contact_s: 13137.0, cruise_speed_mps: 1.0278, heading_deg: 146.7, heading_std_deg: 42.6}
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
    devices: []
    n_targets: 1
- id: test-090
  seed: 200114
  tags: [caribbean, shallow, long_contact, sonar]
  scenario:
    name: gen-200114
    description: 'Drawn by the scenario generator (generator) with seed 200114: caribbean, teos10_xyz
      density, a dive to 304 m over 862 m of water, 5.54 h since contact.'
    host_ship: {lat_deg: 16.5687, lon_deg: -62.1332}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.7, from_deg: 61.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.92, period_s: 6.4, toward_deg: 241.2, wavelength_m: null}
      - {height_m: 1.59, period_s: 8.7, toward_deg: 287.9, wavelength_m: null}
      current:
        speed_mps: 0.67
        toward_deg: 294.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.746, 0.561, 0.331, 0.114, 0.078, 0.077, 0.077, 0.077]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.64
      ingress_rate_m3ps: 0.00228
      ingress_limit_m3: 0.217
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1075.8, last_known_east_m: 1770.5, last_known_depth_m: 304.0, depth_std_m: 19.0,
      time_since_contact_s: 19927.0, cruise_speed_mps: 1.0278, heading_deg: 170.1, heading_std_deg: 15.0}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-091
  seed: 200115
  tags: [ionian, deep, neutral, sonar]
  scenario:
    name: gen-200115
    description: 'Drawn by the scenario generator (generator) with seed 200115: ionian, teos10_xyz density,
      a dive to 238 m over 3372 m of water, 0.16 h since contact.'
    host_ship: {lat_deg: 36.7661, lon_deg: 19.0244}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 2.5, from_deg: 162.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.11, period_s: 1.6, toward_deg: 342.8, wavelength_m: null}
      - {height_m: 0.06, period_s: 8.7, toward_deg: 225.1, wavelength_m: null}
      current:
        speed_mps: 0.225
        toward_deg: 115.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.853, 0.733, 0.552, 0.292, 0.193, 0.177, 0.176, 0.176]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.564
      ingress_rate_m3ps: 0.00143
      ingress_limit_m3: 0.136
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3537.3, last_known_east_m: 3416.7, last_known_depth_m: 238.0, depth_std_m: 34.0,
      time_since_contact_s: 562.0, cruise_speed_mps: 1.0278, heading_deg: 243.9, heading_std_deg: 29.8}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-092
  seed: 200123
  tags: [ionian, mid, slope, rov]
  scenario:
    name: gen-200123
    description: 'Drawn by the scenario generator (generator) with seed 200123: ionian, paper density,
      a dive to 675 m over 1372 m of water, 0.48 h since contact.'
    host_ship: {lat_deg: 39.7547, lon_deg: 17.7011}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.8, from_deg: 268.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.8, period_s: 4.3, toward_deg: 88.9, wavelength_m: null}
      - {height_m: 1.07, period_s: 5.8, toward_deg: 324.5, wavelength_m: null}
      current:
        speed_mps: 0.282
        toward_deg: 330.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.741, 0.569, 0.379, 0.242, 0.229, 0.229, 0.229, 0.229]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.639
      ingress_rate_m3ps: 0.00443
      ingress_limit_m3: 0.77
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1509.5, last_known_east_m: -216.7, last_known_depth_m: 675.0, depth_std_m: 39.0,
      time_since_contact_s: 1739.0, cruise_speed_mps: 1.0278, heading_deg: 266.6, heading_std_deg: 10.0}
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
    devices: []
    n_targets: 1
- id: test-093
  seed: 200128
  tags: [ionian, mid, neutral, rov]
  scenario:
    name: gen-200128
    description: 'Drawn by the scenario generator (generator) with seed 200128: ionian, teos10_xyz density,
      a dive to 548 m over 2994 m of water, 0.22 h since contact.'
    host_ship: {lat_deg: 36.2402, lon_deg: 20.4636}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 13.4, from_deg: 349.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 3.65, period_s: 9.4, toward_deg: 169.4, wavelength_m: null}
      - {height_m: 1.47, period_s: 5.1, toward_deg: 291.1, wavelength_m: null}
      current:
        speed_mps: 0.208
        toward_deg: 353.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.903, 0.819, 0.68, 0.431, 0.281, 0.232, 0.228, 0.228]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.56
      ingress_rate_m3ps: 0.0016
      ingress_limit_m3: 0.112
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -4114.0, last_known_east_m: -2796.0, last_known_depth_m: 548.0, depth_std_m: 15.0,
      time_since_contact_s: 776.0, cruise_speed_mps: 1.0278, heading_deg: 315.7, heading_std_deg: 28.9}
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
    devices: []
    n_targets: 1
- id: test-094
  seed: 200131
  tags: [ionian, mid, slope, neutral, rov]
  scenario:
    name: gen-200131
    description: 'Drawn by the scenario generator (generator) with seed 200131: ionian, teos10 density,
      a dive to 96 m over 1334 m of water, 1.39 h since contact.'
    host_ship: {lat_deg: 36.7407, lon_deg: 21.6572}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.0, from_deg: 154.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.88, period_s: 4.5, toward_deg: 334.9, wavelength_m: null}
      - {height_m: 1.3, period_s: 7.3, toward_deg: 83.7, wavelength_m: null}
      current:
        speed_mps: 0.328
        toward_deg: 221.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.898, 0.808, 0.661, 0.393, 0.229, 0.174, 0.169, 0.169]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.559
      ingress_rate_m3ps: 0.00616
      ingress_limit_m3: 0.118
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -4784.6, last_known_east_m: -175.5, last_known_depth_m: 96.0, depth_std_m: 33.0,
      time_since_contact_s: 5017.0, cruise_speed_mps: 1.0278, heading_deg: 100.9, heading_std_deg: 43.9}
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
    devices: []
    n_targets: 1
- id: test-095
  seed: 200139
  tags: [ionian, shallow, slope, auv]
  scenario:
    name: gen-200139
    description: 'Drawn by the scenario generator (generator) with seed 200139: ionian, teos10 density,
      a dive to 70 m over 992 m of water, 0.16 h since contact.'
    host_ship: {lat_deg: 39.1561, lon_deg: 19.9857}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 2.8, from_deg: 259.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.06, period_s: 1.1, toward_deg: 79.0, wavelength_m: null}
      - {height_m: 0.32, period_s: 6.3, toward_deg: 165.8, wavelength_m: null}
      current:
        speed_mps: 0.105
        toward_deg: 162.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.876, 0.771, 0.607, 0.349, 0.229, 0.204, 0.203, 0.203]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.54
      ingress_rate_m3ps: 0.00993
      ingress_limit_m3: 0.879
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -919.1, last_known_east_m: 453.5, last_known_depth_m: 70.0, depth_std_m: 14.0,
      time_since_contact_s: 574.0, cruise_speed_mps: 1.0278, heading_deg: 359.7, heading_std_deg: 37.8}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-096
  seed: 200165
  tags: [ionian, shallow, slope, auv]
  scenario:
    name: gen-200165
    description: 'Drawn by the scenario generator (generator) with seed 200165: ionian, teos10_xyz density,
      a dive to 359 m over 759 m of water, 0.60 h since contact.'
    host_ship: {lat_deg: 37.3594, lon_deg: 21.397}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.7, from_deg: 218.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.47, period_s: 5.2, toward_deg: 38.9, wavelength_m: null}
      - {height_m: 1.48, period_s: 7.9, toward_deg: 287.9, wavelength_m: null}
      current:
        speed_mps: 0.291
        toward_deg: 189.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.85, 0.729, 0.552, 0.31, 0.227, 0.216, 0.216, 0.216]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.517
      ingress_rate_m3ps: 0.00145
      ingress_limit_m3: 0.896
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1350.6, last_known_east_m: 3616.7, last_known_depth_m: 359.0, depth_std_m: 27.0,
      time_since_contact_s: 2160.0, cruise_speed_mps: 1.0278, heading_deg: 359.7, heading_std_deg: 40.4}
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
    device: auv
    devices: []
    n_targets: 1
- id: test-097
  seed: 200167
  tags: [ionian, deep, slope, long_contact, sonar]
  scenario:
    name: gen-200167
    description: 'Drawn by the scenario generator (generator) with seed 200167: ionian, paper density,
      a dive to 124 m over 3228 m of water, 4.60 h since contact.'
    host_ship: {lat_deg: 36.6984, lon_deg: 21.4498}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 13.5, from_deg: 304.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.34, period_s: 4.8, toward_deg: 124.8, wavelength_m: null}
      - {height_m: 1.23, period_s: 8.3, toward_deg: 177.5, wavelength_m: null}
      current:
        speed_mps: 0.284
        toward_deg: 242.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.904, 0.821, 0.684, 0.439, 0.293, 0.245, 0.242, 0.242]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.639
      ingress_rate_m3ps: 0.00548
      ingress_limit_m3: 0.809
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1329.0, last_known_east_m: -3590.9, last_known_depth_m: 124.0, depth_std_m: 20.0,
      time_since_contact_s: 16575.0, cruise_speed_mps: 1.0278, heading_deg: 136.8, heading_std_deg: 14.3}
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
    device: sonar
    devices: []
    n_targets: 1
- id: test-098
  seed: 200196
  tags: [ionian, shallow, slope, long_contact, rov]
  scenario:
    name: gen-200196
    description: 'Drawn by the scenario generator (generator) with seed 200196: ionian, teos10 density,
      a dive to 591 m over 753 m of water, 4.20 h since contact.'
    host_ship: {lat_deg: 37.523, lon_deg: 20.9562}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.0, from_deg: 45.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.97, period_s: 4.6, toward_deg: 225.6, wavelength_m: null}
      - {height_m: 0.27, period_s: 6.7, toward_deg: 302.7, wavelength_m: null}
      current:
        speed_mps: 0.373
        toward_deg: 309.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.775, 0.604, 0.373, 0.117, 0.058, 0.054, 0.054, 0.054]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.559
      ingress_rate_m3ps: 0.00216
      ingress_limit_m3: 0.403
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 84.7, last_known_east_m: -421.4, last_known_depth_m: 591.0, depth_std_m: 22.0,
      time_since_contact_s: 15103.0, cruise_speed_mps: 1.0278, heading_deg: 282.2, heading_std_deg: 40.4}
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
    devices: []
    n_targets: 1
- id: test-099
  seed: 200210
  tags: [ionian, shallow, slope, rov]
  scenario:
    name: gen-200210
    description: 'Drawn by the scenario generator (generator) with seed 200210: ionian, teos10_xyz density,
      a dive to 76 m over 580 m of water, 0.44 h since contact.'
    host_ship: {lat_deg: 38.8432, lon_deg: 17.0609}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.7, from_deg: 116.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.5, period_s: 5.6, toward_deg: 296.0, wavelength_m: null}
      - {height_m: 0.22, period_s: 6.7, toward_deg: 204.5, wavelength_m: null}
      current:
        speed_mps: 0.287
        toward_deg: 290.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.89, 0.793, 0.632, 0.332, 0.14, 0.069, 0.062, 0.062]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.547
      ingress_rate_m3ps: 0.00213
      ingress_limit_m3: 0.414
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1822.9, last_known_east_m: -2400.1, last_known_depth_m: 76.0, depth_std_m: 12.0,
      time_since_contact_s: 1586.0, cruise_speed_mps: 1.0278, heading_deg: 190.3, heading_std_deg: 12.6}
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
    devices: []
    n_targets: 1
