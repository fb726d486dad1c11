# Frozen benchmark suite 'test-fleet', version 1. It never changes once published:
# results name this suite, its version and the code's version; a new draw is a new
# version. Drawn by scripts/make_suites.py with the shipped configs/generator.yaml;
# each entry holds its whole scenario, so later code defaults cannot change it.
# Reproduce one entry: subsearch scenario --seed SEED --out s.yaml [--fleet]
# (with the generator of the code version that drew the suite).
#
# 50 fleet instances from generator seeds 300,000..399,999. Tags at the last known position: sea;
# shallow (< 1000 m), mid, deep (>= 3000 m); slope (seabed gradient >= 0.05); neutral (>= 50% of a
# 300-particle drift at neutral buoyancy); long_contact (>= 2 h since contact); the device, or
# devices-N and targets-K.
suite: test-fleet
version: 1
fleet: true
episode_seed: 0
description: '50 fleet instances from generator seeds 300,000..399,999. Tags at the last known position:
  sea; shallow (< 1000 m), mid, deep (>= 3000 m); slope (seabed gradient >= 0.05); neutral (>= 50% of
  a 300-particle drift at neutral buoyancy); long_contact (>= 2 h since contact); the device, or devices-N
  and targets-K.'
entries:
- id: test-fleet-000
  seed: 300000
  tags: [caribbean, deep, neutral, devices-2, targets-3]
  scenario:
    name: gen-300000
    description: 'Drawn by the scenario generator (generator) with seed 300000: caribbean, teos10_xyz
      density, a dive to 191 m over 5004 m of water, 1.13 h since contact.'
    host_ship: {lat_deg: 17.1773, lon_deg: -66.8073}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.8, from_deg: 103.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.3, period_s: 5.6, toward_deg: 283.6, wavelength_m: null}
      - {height_m: 2.22, period_s: 8.2, toward_deg: 290.3, wavelength_m: null}
      current:
        speed_mps: 0.577
        toward_deg: 259.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.88, 0.778, 0.616, 0.346, 0.209, 0.174, 0.173, 0.173]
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
      ingress_rate_m3ps: 0.0023
      ingress_limit_m3: 0.243
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2500.9, last_known_east_m: 204.1, last_known_depth_m: 191.0, depth_std_m: 15.0,
      time_since_contact_s: 4077.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 28.1}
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
- id: test-fleet-001
  seed: 300001
  tags: [caribbean, deep, devices-1, targets-2]
  scenario:
    name: gen-300001
    description: 'Drawn by the scenario generator (generator) with seed 300001: caribbean, teos10 density,
      a dive to 224 m over 5408 m of water, 1.53 h since contact.'
    host_ship: {lat_deg: 22.436, lon_deg: -70.4421}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.9, from_deg: 54.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.46, period_s: 5.4, toward_deg: 234.2, wavelength_m: null}
      - {height_m: 1.07, period_s: 12.4, toward_deg: 293.9, wavelength_m: null}
      current:
        speed_mps: 0.476
        toward_deg: 288.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.944, 0.893, 0.799, 0.583, 0.371, 0.208, 0.155, 0.152]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.583
      ingress_rate_m3ps: 0.000753
      ingress_limit_m3: 0.736
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1948.9, last_known_east_m: -2939.4, last_known_depth_m: 224.0, depth_std_m: 24.0,
      time_since_contact_s: 5501.0, cruise_speed_mps: 1.0278, heading_deg: 204.0, heading_std_deg: 28.7}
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
    n_targets: 2
- id: test-fleet-002
  seed: 300002
  tags: [caribbean, mid, devices-2, targets-1]
  scenario:
    name: gen-300002
    description: 'Drawn by the scenario generator (generator) with seed 300002: caribbean, teos10 density,
      a dive to 535 m over 1987 m of water, 0.10 h since contact.'
    host_ship: {lat_deg: 17.5927, lon_deg: -80.0946}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.5, from_deg: 86.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.92, period_s: 4.5, toward_deg: 266.8, wavelength_m: null}
      - {height_m: 2.18, period_s: 7.5, toward_deg: 272.0, wavelength_m: null}
      current:
        speed_mps: 0.245
        toward_deg: 286.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.934, 0.873, 0.765, 0.535, 0.338, 0.218, 0.193, 0.192]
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
      ingress_rate_m3ps: 0.00871
      ingress_limit_m3: 0.233
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -4315.0, last_known_east_m: -1705.5, last_known_depth_m: 535.0, depth_std_m: 26.0,
      time_since_contact_s: 375.0, cruise_speed_mps: 1.0278, heading_deg: 56.0, heading_std_deg: 38.2}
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
    n_targets: 1
- id: test-fleet-003
  seed: 300003
  tags: [caribbean, deep, long_contact, devices-3, targets-3]
  scenario:
    name: gen-300003
    description: 'Drawn by the scenario generator (generator) with seed 300003: caribbean, teos10_xyz
      density, a dive to 331 m over 3900 m of water, 2.02 h since contact.'
    host_ship: {lat_deg: 15.5716, lon_deg: -73.7418}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.5, from_deg: 62.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.04, period_s: 4.9, toward_deg: 242.7, wavelength_m: null}
      - {height_m: 1.98, period_s: 7.6, toward_deg: 236.5, wavelength_m: null}
      current:
        speed_mps: 0.363
        toward_deg: 303.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.847, 0.72, 0.53, 0.253, 0.144, 0.126, 0.126, 0.126]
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
      ingress_rate_m3ps: 0.0181
      ingress_limit_m3: 0.523
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 4252.0, last_known_east_m: 38.4, last_known_depth_m: 331.0, depth_std_m: 40.0,
      time_since_contact_s: 7264.0, cruise_speed_mps: 1.0278, heading_deg: 243.6, heading_std_deg: 32.8}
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
- id: test-fleet-004
  seed: 300004
  tags: [caribbean, deep, devices-2, targets-1]
  scenario:
    name: gen-300004
    description: 'Drawn by the scenario generator (generator) with seed 300004: caribbean, teos10 density,
      a dive to 77 m over 5225 m of water, 0.10 h since contact.'
    host_ship: {lat_deg: 21.4052, lon_deg: -68.6913}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.9, from_deg: 55.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.03, period_s: 6.4, toward_deg: 235.7, wavelength_m: null}
      - {height_m: 1.98, period_s: 8.8, toward_deg: 290.4, wavelength_m: null}
      current:
        speed_mps: 0.311
        toward_deg: 302.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.9, 0.813, 0.669, 0.41, 0.254, 0.202, 0.198, 0.198]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.643
      ingress_rate_m3ps: 0.00779
      ingress_limit_m3: 0.549
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -705.8, last_known_east_m: 538.6, last_known_depth_m: 77.0, depth_std_m: 16.0,
      time_since_contact_s: 350.0, cruise_speed_mps: 1.0278, heading_deg: 16.5, heading_std_deg: 36.4}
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
    devices: [sonar, rov]
    n_targets: 1
- id: test-fleet-005
  seed: 300005
  tags: [ionian, mid, devices-3, targets-2]
  scenario:
    name: gen-300005
    description: 'Drawn by the scenario generator (generator) with seed 300005: ionian, teos10_xyz density,
      a dive to 126 m over 2021 m of water, 1.14 h since contact.'
    host_ship: {lat_deg: 38.8388, lon_deg: 17.9102}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.0, from_deg: 263.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.29, period_s: 5.6, toward_deg: 83.2, wavelength_m: null}
      - {height_m: 0.14, period_s: 5.1, toward_deg: 164.6, wavelength_m: null}
      current:
        speed_mps: 0.366
        toward_deg: 225.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.9, 0.811, 0.666, 0.401, 0.238, 0.182, 0.178, 0.178]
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
      ingress_rate_m3ps: 0.00417
      ingress_limit_m3: 0.29
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 4591.3, last_known_east_m: -1372.0, last_known_depth_m: 126.0, depth_std_m: 12.0,
      time_since_contact_s: 4117.0, cruise_speed_mps: 1.0278, heading_deg: 283.3, heading_std_deg: 24.9}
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
    devices: [auv, rov, sonar]
    n_targets: 2
- id: test-fleet-006
  seed: 300006
  tags: [caribbean, mid, devices-3, targets-2]
  scenario:
    name: gen-300006
    description: 'Drawn by the scenario generator (generator) with seed 300006: caribbean, teos10 density,
      a dive to 584 m over 2643 m of water, 1.11 h since contact.'
    host_ship: {lat_deg: 20.5246, lon_deg: -70.3986}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.0, from_deg: 100.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.51, period_s: 7.6, toward_deg: 280.0, wavelength_m: null}
      - {height_m: 2.3, period_s: 11.8, toward_deg: 250.6, wavelength_m: null}
      current:
        speed_mps: 0.991
        toward_deg: 288.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.868, 0.755, 0.573, 0.261, 0.092, 0.045, 0.042, 0.042]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.596
      ingress_rate_m3ps: 0.00773
      ingress_limit_m3: 0.317
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -859.4, last_known_east_m: 4007.1, last_known_depth_m: 584.0, depth_std_m: 30.0,
      time_since_contact_s: 3991.0, cruise_speed_mps: 1.0278, heading_deg: 59.0, heading_std_deg: 42.6}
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
- id: test-fleet-007
  seed: 300007
  tags: [ionian, mid, devices-3, targets-1]
  scenario:
    name: gen-300007
    description: 'Drawn by the scenario generator (generator) with seed 300007: ionian, teos10_xyz density,
      a dive to 60 m over 1176 m of water, 0.42 h since contact.'
    host_ship: {lat_deg: 39.0855, lon_deg: 19.0244}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.6, from_deg: 243.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.32, period_s: 2.3, toward_deg: 63.9, wavelength_m: null}
      - {height_m: 0.18, period_s: 6.9, toward_deg: 189.7, wavelength_m: null}
      current:
        speed_mps: 0.358
        toward_deg: 127.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.701, 0.506, 0.298, 0.157, 0.145, 0.145, 0.145, 0.145]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.59
      ingress_rate_m3ps: 0.00207
      ingress_limit_m3: 0.922
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 525.4, last_known_east_m: -1662.5, last_known_depth_m: 60.0, depth_std_m: 20.0,
      time_since_contact_s: 1522.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 36.1}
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
    devices: [auv, rov, sonar]
    n_targets: 1
- id: test-fleet-008
  seed: 300008
  tags: [caribbean, deep, long_contact, devices-2, targets-1]
  scenario:
    name: gen-300008
    description: 'Drawn by the scenario generator (generator) with seed 300008: caribbean, teos10 density,
      a dive to 249 m over 5591 m of water, 5.30 h since contact.'
    host_ship: {lat_deg: 21.8354, lon_deg: -65.8639}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.1, from_deg: 86.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.21, period_s: 2.0, toward_deg: 266.4, wavelength_m: null}
      - {height_m: 1.15, period_s: 10.6, toward_deg: 265.7, wavelength_m: null}
      current:
        speed_mps: 0.573
        toward_deg: 279.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.885, 0.786, 0.625, 0.342, 0.182, 0.134, 0.131, 0.131]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.636
      ingress_rate_m3ps: 0.0175
      ingress_limit_m3: 0.992
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -83.6, last_known_east_m: -1908.8, last_known_depth_m: 249.0, depth_std_m: 14.0,
      time_since_contact_s: 19088.0, cruise_speed_mps: 1.0278, heading_deg: 217.2, heading_std_deg: 36.4}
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
    devices: [rov, auv]
    n_targets: 1
- id: test-fleet-009
  seed: 300009
  tags: [ionian, mid, long_contact, devices-1, targets-3]
  scenario:
    name: gen-300009
    description: 'Drawn by the scenario generator (generator) with seed 300009: ionian, teos10_xyz density,
      a dive to 127 m over 1573 m of water, 5.13 h since contact.'
    host_ship: {lat_deg: 37.3356, lon_deg: 21.1425}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.5, from_deg: 47.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.22, period_s: 2.0, toward_deg: 227.8, wavelength_m: null}
      - {height_m: 0.73, period_s: 5.3, toward_deg: 93.2, wavelength_m: null}
      current:
        speed_mps: 0.196
        toward_deg: 299.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.699, 0.506, 0.303, 0.172, 0.163, 0.162, 0.162, 0.162]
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
      ingress_rate_m3ps: 0.000952
      ingress_limit_m3: 0.267
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 634.7, last_known_east_m: -911.1, last_known_depth_m: 127.0, depth_std_m: 20.0,
      time_since_contact_s: 18479.0, cruise_speed_mps: 1.0278, heading_deg: 103.7, heading_std_deg: 22.7}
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
- id: test-fleet-010
  seed: 300010
  tags: [caribbean, deep, slope, devices-2, targets-1]
  scenario:
    name: gen-300010
    description: 'Drawn by the scenario generator (generator) with seed 300010: caribbean, teos10_xyz
      density, a dive to 886 m over 3488 m of water, 0.12 h since contact.'
    host_ship: {lat_deg: 20.3537, lon_deg: -70.7401}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.2, from_deg: 102.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.37, period_s: 3.0, toward_deg: 282.1, wavelength_m: null}
      - {height_m: 1.08, period_s: 11.6, toward_deg: 279.3, wavelength_m: null}
      current:
        speed_mps: 0.394
        toward_deg: 259.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.804, 0.655, 0.452, 0.223, 0.169, 0.165, 0.165, 0.165]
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
      ingress_rate_m3ps: 0.014
      ingress_limit_m3: 0.823
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1156.0, last_known_east_m: -3555.9, last_known_depth_m: 886.0, depth_std_m: 13.0,
      time_since_contact_s: 437.0, cruise_speed_mps: 1.0278, heading_deg: 5.7, heading_std_deg: 30.1}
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
    devices: [sonar, rov]
    n_targets: 1
- id: test-fleet-011
  seed: 300011
  tags: [ionian, deep, neutral, devices-1, targets-1]
  scenario:
    name: gen-300011
    description: 'Drawn by the scenario generator (generator) with seed 300011: ionian, paper density,
      a dive to 409 m over 3614 m of water, 0.33 h since contact.'
    host_ship: {lat_deg: 36.1907, lon_deg: 18.87}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.4, from_deg: 324.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.54, period_s: 3.2, toward_deg: 144.4, wavelength_m: null}
      - {height_m: 1.2, period_s: 7.5, toward_deg: 301.2, wavelength_m: null}
      current:
        speed_mps: 0.176
        toward_deg: 158.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.773, 0.615, 0.427, 0.269, 0.249, 0.248, 0.248, 0.248]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.634
      ingress_rate_m3ps: 0.00153
      ingress_limit_m3: 0.058
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 738.0, last_known_east_m: 2633.5, last_known_depth_m: 409.0, depth_std_m: 22.0,
      time_since_contact_s: 1170.0, cruise_speed_mps: 1.0278, heading_deg: 302.5, heading_std_deg: 28.7}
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
    devices: [sonar]
    n_targets: 1
- id: test-fleet-012
  seed: 300012
  tags: [caribbean, deep, long_contact, devices-2, targets-2]
  scenario:
    name: gen-300012
    description: 'Drawn by the scenario generator (generator) with seed 300012: caribbean, teos10_xyz
      density, a dive to 863 m over 5117 m of water, 2.51 h since contact.'
    host_ship: {lat_deg: 17.2575, lon_deg: -67.1311}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.4, from_deg: 77.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.02, period_s: 4.5, toward_deg: 257.8, wavelength_m: null}
      - {height_m: 0.78, period_s: 7.4, toward_deg: 271.0, wavelength_m: null}
      current:
        speed_mps: 0.888
        toward_deg: 291.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.881, 0.778, 0.615, 0.343, 0.203, 0.166, 0.164, 0.164]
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
      ingress_rate_m3ps: 0.00685
      ingress_limit_m3: 0.729
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 838.4, last_known_east_m: -1184.6, last_known_depth_m: 863.0, depth_std_m: 37.0,
      time_since_contact_s: 9053.0, cruise_speed_mps: 1.0278, heading_deg: 199.1, heading_std_deg: 17.5}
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
    n_targets: 2
- id: test-fleet-013
  seed: 300013
  tags: [ionian, mid, slope, devices-3, targets-2]
  scenario:
    name: gen-300013
    description: 'Drawn by the scenario generator (generator) with seed 300013: ionian, teos10_xyz density,
      a dive to 71 m over 1821 m of water, 0.13 h since contact.'
    host_ship: {lat_deg: 38.6945, lon_deg: 20.2748}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 2.1, from_deg: 294.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.05, period_s: 1.0, toward_deg: 114.4, wavelength_m: null}
      - {height_m: 0.3, period_s: 8.8, toward_deg: 24.5, wavelength_m: null}
      current:
        speed_mps: 0.241
        toward_deg: 95.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.724, 0.548, 0.365, 0.25, 0.242, 0.242, 0.242, 0.242]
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
      ingress_rate_m3ps: 0.00383
      ingress_limit_m3: 0.951
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2072.3, last_known_east_m: -4020.6, last_known_depth_m: 71.0, depth_std_m: 38.0,
      time_since_contact_s: 470.0, cruise_speed_mps: 1.0278, heading_deg: 355.8, heading_std_deg: 38.0}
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
    devices: [sonar, rov, auv]
    n_targets: 2
- id: test-fleet-014
  seed: 300014
  tags: [ionian, mid, devices-1, targets-1]
  scenario:
    name: gen-300014
    description: 'Drawn by the scenario generator (generator) with seed 300014: ionian, paper density,
      a dive to 62 m over 2252 m of water, 0.50 h since contact.'
    host_ship: {lat_deg: 36.917, lon_deg: 21.1515}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.6, from_deg: 147.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.36, period_s: 2.8, toward_deg: 327.7, wavelength_m: null}
      - {height_m: 0.88, period_s: 5.4, toward_deg: 273.1, wavelength_m: null}
      current:
        speed_mps: 0.134
        toward_deg: 150.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.804, 0.659, 0.472, 0.283, 0.247, 0.245, 0.245, 0.245]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.671
      ingress_rate_m3ps: 0.00479
      ingress_limit_m3: 0.764
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 508.8, last_known_east_m: 2003.7, last_known_depth_m: 62.0, depth_std_m: 35.0,
      time_since_contact_s: 1804.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 35.9}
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
    devices: [sonar]
    n_targets: 1
- id: test-fleet-015
  seed: 300015
  tags: [ionian, mid, slope, devices-1, targets-3]
  scenario:
    name: gen-300015
    description: 'Drawn by the scenario generator (generator) with seed 300015: ionian, paper density,
      a dive to 184 m over 1210 m of water, 0.89 h since contact.'
    host_ship: {lat_deg: 36.9022, lon_deg: 15.381}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.7, from_deg: 159.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.24, period_s: 4.6, toward_deg: 339.2, wavelength_m: null}
      - {height_m: 0.17, period_s: 7.7, toward_deg: 99.9, wavelength_m: null}
      current:
        speed_mps: 0.21
        toward_deg: 101.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.721, 0.529, 0.306, 0.126, 0.105, 0.105, 0.105, 0.105]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.61
      ingress_rate_m3ps: 0.00326
      ingress_limit_m3: 0.722
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -45.2, last_known_east_m: 155.2, last_known_depth_m: 184.0, depth_std_m: 36.0,
      time_since_contact_s: 3194.0, cruise_speed_mps: 1.0278, heading_deg: 122.4, heading_std_deg: 33.1}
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
- id: test-fleet-016
  seed: 300016
  tags: [caribbean, deep, devices-2, targets-2]
  scenario:
    name: gen-300016
    description: 'Drawn by the scenario generator (generator) with seed 300016: caribbean, teos10 density,
      a dive to 70 m over 3228 m of water, 0.15 h since contact.'
    host_ship: {lat_deg: 9.9124, lon_deg: -77.0013}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.8, from_deg: 70.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.55, period_s: 5.9, toward_deg: 250.5, wavelength_m: null}
      - {height_m: 2.11, period_s: 7.1, toward_deg: 276.2, wavelength_m: null}
      current:
        speed_mps: 0.239
        toward_deg: 269.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.816, 0.67, 0.465, 0.206, 0.131, 0.123, 0.123, 0.123]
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
      ingress_rate_m3ps: 0.0109
      ingress_limit_m3: 0.455
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1576.7, last_known_east_m: -239.5, last_known_depth_m: 70.0, depth_std_m: 36.0,
      time_since_contact_s: 533.0, cruise_speed_mps: 1.0278, heading_deg: 164.1, heading_std_deg: 11.2}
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
    devices: [rov, auv]
    n_targets: 2
- id: test-fleet-017
  seed: 300017
  tags: [ionian, deep, long_contact, devices-1, targets-3]
  scenario:
    name: gen-300017
    description: 'Drawn by the scenario generator (generator) with seed 300017: ionian, teos10 density,
      a dive to 228 m over 3202 m of water, 2.21 h since contact.'
    host_ship: {lat_deg: 36.664, lon_deg: 19.7491}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.9, from_deg: 48.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.19, period_s: 1.8, toward_deg: 228.0, wavelength_m: null}
      - {height_m: 1.03, period_s: 5.6, toward_deg: 271.3, wavelength_m: null}
      current:
        speed_mps: 0.254
        toward_deg: 101.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.878, 0.774, 0.61, 0.341, 0.206, 0.173, 0.172, 0.172]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.502
      ingress_rate_m3ps: 0.00212
      ingress_limit_m3: 0.914
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -4766.8, last_known_east_m: 1399.8, last_known_depth_m: 228.0, depth_std_m: 13.0,
      time_since_contact_s: 7968.0, cruise_speed_mps: 1.0278, heading_deg: 93.7, heading_std_deg: 28.5}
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
- id: test-fleet-018
  seed: 300018
  tags: [caribbean, mid, neutral, long_contact, devices-3, targets-2]
  scenario:
    name: gen-300018
    description: 'Drawn by the scenario generator (generator) with seed 300018: caribbean, teos10_xyz
      density, a dive to 226 m over 2631 m of water, 3.25 h since contact.'
    host_ship: {lat_deg: 21.2183, lon_deg: -74.9215}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.2, from_deg: 93.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.18, period_s: 4.8, toward_deg: 273.4, wavelength_m: null}
      - {height_m: 1.68, period_s: 11.7, toward_deg: 242.8, wavelength_m: null}
      current:
        speed_mps: 0.79
        toward_deg: 248.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.913, 0.835, 0.703, 0.444, 0.261, 0.18, 0.171, 0.171]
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
      ingress_rate_m3ps: 0.000821
      ingress_limit_m3: 0.076
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2302.1, last_known_east_m: 2003.7, last_known_depth_m: 226.0, depth_std_m: 21.0,
      time_since_contact_s: 11713.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 40.2}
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
    n_targets: 2
- id: test-fleet-019
  seed: 300019
  tags: [ionian, mid, slope, long_contact, devices-3, targets-3]
  scenario:
    name: gen-300019
    description: 'Drawn by the scenario generator (generator) with seed 300019: ionian, teos10 density,
      a dive to 355 m over 1070 m of water, 2.87 h since contact.'
    host_ship: {lat_deg: 37.5081, lon_deg: 21.045}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 13.3, from_deg: 323.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.68, period_s: 7.6, toward_deg: 143.4, wavelength_m: null}
      - {height_m: 0.13, period_s: 7.3, toward_deg: 149.6, wavelength_m: null}
      current:
        speed_mps: 0.157
        toward_deg: 282.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.835, 0.704, 0.515, 0.271, 0.195, 0.186, 0.186, 0.186]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.523
      ingress_rate_m3ps: 0.0186
      ingress_limit_m3: 0.559
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1253.7, last_known_east_m: 100.7, last_known_depth_m: 355.0, depth_std_m: 12.0,
      time_since_contact_s: 10317.0, cruise_speed_mps: 1.0278, heading_deg: 285.8, heading_std_deg: 32.9}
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
    devices: [sonar, auv, rov]
    n_targets: 3
- id: test-fleet-020
  seed: 300020
  tags: [caribbean, deep, long_contact, devices-3, targets-1]
  scenario:
    name: gen-300020
    description: 'Drawn by the scenario generator (generator) with seed 300020: caribbean, teos10 density,
      a dive to 68 m over 3565 m of water, 2.21 h since contact.'
    host_ship: {lat_deg: 15.2555, lon_deg: -71.8686}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.0, from_deg: 100.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.65, period_s: 6.3, toward_deg: 280.0, wavelength_m: null}
      - {height_m: 1.2, period_s: 8.2, toward_deg: 273.5, wavelength_m: null}
      current:
        speed_mps: 0.473
        toward_deg: 308.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.95, 0.902, 0.816, 0.616, 0.414, 0.253, 0.196, 0.192]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.57
      ingress_rate_m3ps: 0.00187
      ingress_limit_m3: 0.897
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -611.8, last_known_east_m: -1532.3, last_known_depth_m: 68.0, depth_std_m: 14.0,
      time_since_contact_s: 7955.0, cruise_speed_mps: 1.0278, heading_deg: 235.6, heading_std_deg: 33.2}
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
    devices: [auv, sonar, rov]
    n_targets: 1
- id: test-fleet-021
  seed: 300021
  tags: [ionian, deep, devices-3, targets-2]
  scenario:
    name: gen-300021
    description: 'Drawn by the scenario generator (generator) with seed 300021: ionian, teos10_xyz density,
      a dive to 654 m over 3600 m of water, 0.10 h since contact.'
    host_ship: {lat_deg: 36.9575, lon_deg: 18.4273}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 3.1, from_deg: 191.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.07, period_s: 1.1, toward_deg: 11.0, wavelength_m: null}
      - {height_m: 0.65, period_s: 7.8, toward_deg: 30.0, wavelength_m: null}
      current:
        speed_mps: 0.24
        toward_deg: 252.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.901, 0.813, 0.664, 0.382, 0.192, 0.116, 0.108, 0.108]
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
      ingress_rate_m3ps: 0.00423
      ingress_limit_m3: 0.408
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1492.7, last_known_east_m: -350.5, last_known_depth_m: 654.0, depth_std_m: 40.0,
      time_since_contact_s: 375.0, cruise_speed_mps: 1.0278, heading_deg: 57.4, heading_std_deg: 26.6}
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
- id: test-fleet-022
  seed: 300022
  tags: [ionian, deep, neutral, devices-2, targets-1]
  scenario:
    name: gen-300022
    description: 'Drawn by the scenario generator (generator) with seed 300022: ionian, teos10_xyz density,
      a dive to 305 m over 3290 m of water, 0.58 h since contact.'
    host_ship: {lat_deg: 36.8698, lon_deg: 17.1019}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.2, from_deg: 314.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.53, period_s: 3.4, toward_deg: 134.6, wavelength_m: null}
      - {height_m: 1.48, period_s: 6.2, toward_deg: 328.9, wavelength_m: null}
      current:
        speed_mps: 0.397
        toward_deg: 58.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.661, 0.455, 0.252, 0.139, 0.133, 0.133, 0.133, 0.133]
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
      ingress_rate_m3ps: 0.015
      ingress_limit_m3: 0.28
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 504.9, last_known_east_m: -1222.8, last_known_depth_m: 305.0, depth_std_m: 30.0,
      time_since_contact_s: 2077.0, cruise_speed_mps: 1.0278, heading_deg: 217.2, heading_std_deg: 26.6}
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
- id: test-fleet-023
  seed: 300023
  tags: [ionian, deep, neutral, devices-3, targets-3]
  scenario:
    name: gen-300023
    description: 'Drawn by the scenario generator (generator) with seed 300023: ionian, teos10_xyz density,
      a dive to 430 m over 3403 m of water, 0.18 h since contact.'
    host_ship: {lat_deg: 37.1258, lon_deg: 19.6449}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.7, from_deg: 255.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.47, period_s: 7.6, toward_deg: 75.6, wavelength_m: null}
      - {height_m: 0.04, period_s: 7.5, toward_deg: 43.6, wavelength_m: null}
      current:
        speed_mps: 0.329
        toward_deg: 273.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.895, 0.804, 0.653, 0.383, 0.221, 0.168, 0.164, 0.164]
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
      ingress_rate_m3ps: 0.00358
      ingress_limit_m3: 0.19
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1949.0, last_known_east_m: -367.5, last_known_depth_m: 430.0, depth_std_m: 15.0,
      time_since_contact_s: 660.0, cruise_speed_mps: 1.0278, heading_deg: 134.9, heading_std_deg: 20.6}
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
    n_targets: 3
- id: test-fleet-024
  seed: 300024
  tags: [ionian, mid, long_contact, devices-2, targets-1]
  scenario:
    name: gen-300024
    description: 'Drawn by the scenario generator (generator) with seed 300024: ionian, teos10 density,
      a dive to 734 m over 2337 m of water, 5.76 h since contact.'
    host_ship: {lat_deg: 38.858, lon_deg: 18.0719}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.6, from_deg: 352.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.15, period_s: 7.1, toward_deg: 172.5, wavelength_m: null}
      - {height_m: 1.15, period_s: 5.4, toward_deg: 74.0, wavelength_m: null}
      current:
        speed_mps: 0.207
        toward_deg: 144.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.696, 0.508, 0.319, 0.208, 0.201, 0.201, 0.201, 0.201]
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
      ingress_rate_m3ps: 0.0008
      ingress_limit_m3: 0.406
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -528.3, last_known_east_m: 188.0, last_known_depth_m: 734.0, depth_std_m: 21.0,
      time_since_contact_s: 20729.0, cruise_speed_mps: 1.0278, heading_deg: 235.7, heading_std_deg: 10.4}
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
    n_targets: 1
- id: test-fleet-025
  seed: 300025
  tags: [caribbean, mid, devices-2, targets-3]
  scenario:
    name: gen-300025
    description: 'Drawn by the scenario generator (generator) with seed 300025: caribbean, teos10_xyz
      density, a dive to 956 m over 2798 m of water, 0.46 h since contact.'
    host_ship: {lat_deg: 11.8045, lon_deg: -79.4437}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.9, from_deg: 47.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.44, period_s: 3.2, toward_deg: 227.9, wavelength_m: null}
      - {height_m: 1.64, period_s: 11.9, toward_deg: 230.6, wavelength_m: null}
      current:
        speed_mps: 0.216
        toward_deg: 305.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.772, 0.599, 0.368, 0.113, 0.056, 0.053, 0.053, 0.053]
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
      ingress_rate_m3ps: 0.0103
      ingress_limit_m3: 0.966
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2420.2, last_known_east_m: 1909.4, last_known_depth_m: 956.0, depth_std_m: 40.0,
      time_since_contact_s: 1671.0, cruise_speed_mps: 1.0278, heading_deg: 351.2, heading_std_deg: 17.8}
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
    devices: [auv, rov]
    n_targets: 3
- id: test-fleet-026
  seed: 300026
  tags: [ionian, shallow, slope, devices-3, targets-2]
  scenario:
    name: gen-300026
    description: 'Drawn by the scenario generator (generator) with seed 300026: ionian, teos10 density,
      a dive to 112 m over 729 m of water, 0.31 h since contact.'
    host_ship: {lat_deg: 39.7671, lon_deg: 17.8202}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.2, from_deg: 203.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.34, period_s: 7.2, toward_deg: 23.2, wavelength_m: null}
      - {height_m: 0.18, period_s: 5.3, toward_deg: 112.7, wavelength_m: null}
      current:
        speed_mps: 0.234
        toward_deg: 174.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.802, 0.654, 0.462, 0.262, 0.223, 0.221, 0.221, 0.221]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.591
      ingress_rate_m3ps: 0.00126
      ingress_limit_m3: 0.581
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 856.4, last_known_east_m: -787.5, last_known_depth_m: 112.0, depth_std_m: 26.0,
      time_since_contact_s: 1128.0, cruise_speed_mps: 1.0278, heading_deg: 116.0, heading_std_deg: 30.1}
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
    devices: [auv, rov, sonar]
    n_targets: 2
- id: test-fleet-027
  seed: 300027
  tags: [caribbean, deep, devices-1, targets-1]
  scenario:
    name: gen-300027
    description: 'Drawn by the scenario generator (generator) with seed 300027: caribbean, teos10 density,
      a dive to 592 m over 3818 m of water, 0.12 h since contact.'
    host_ship: {lat_deg: 15.3863, lon_deg: -69.398}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.9, from_deg: 93.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.87, period_s: 6.2, toward_deg: 273.2, wavelength_m: null}
      - {height_m: 2.46, period_s: 12.0, toward_deg: 262.9, wavelength_m: null}
      current:
        speed_mps: 0.935
        toward_deg: 272.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.86, 0.744, 0.567, 0.303, 0.193, 0.173, 0.173, 0.173]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.596
      ingress_rate_m3ps: 0.00789
      ingress_limit_m3: 0.362
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1175.4, last_known_east_m: 1013.6, last_known_depth_m: 592.0, depth_std_m: 26.0,
      time_since_contact_s: 420.0, cruise_speed_mps: 1.0278, heading_deg: 279.8, heading_std_deg: 10.2}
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
    devices: [rov]
    n_targets: 1
- id: test-fleet-028
  seed: 300028
  tags: [caribbean, deep, long_contact, devices-3, targets-2]
  scenario:
    name: gen-300028
    description: 'Drawn by the scenario generator (generator) with seed 300028: caribbean, teos10 density,
      a dive to 615 m over 5404 m of water, 3.37 h since contact.'
    host_ship: {lat_deg: 21.4151, lon_deg: -65.4536}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.4, from_deg: 89.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.5, period_s: 3.4, toward_deg: 269.4, wavelength_m: null}
      - {height_m: 1.21, period_s: 10.4, toward_deg: 284.2, wavelength_m: null}
      current:
        speed_mps: 0.454
        toward_deg: 282.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.939, 0.883, 0.781, 0.554, 0.34, 0.19, 0.148, 0.145]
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
      ingress_rate_m3ps: 0.00279
      ingress_limit_m3: 0.746
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -191.2, last_known_east_m: -1472.4, last_known_depth_m: 615.0, depth_std_m: 24.0,
      time_since_contact_s: 12119.0, cruise_speed_mps: 1.0278, heading_deg: 4.2, heading_std_deg: 15.4}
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
- id: test-fleet-029
  seed: 300029
  tags: [ionian, mid, slope, long_contact, devices-3, targets-1]
  scenario:
    name: gen-300029
    description: 'Drawn by the scenario generator (generator) with seed 300029: ionian, teos10 density,
      a dive to 457 m over 1420 m of water, 4.00 h since contact.'
    host_ship: {lat_deg: 38.74, lon_deg: 17.2165}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 2.2, from_deg: 40.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.05, period_s: 1.0, toward_deg: 220.5, wavelength_m: null}
      - {height_m: 0.46, period_s: 7.5, toward_deg: 90.8, wavelength_m: null}
      current:
        speed_mps: 0.393
        toward_deg: 306.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.92, 0.848, 0.725, 0.475, 0.287, 0.195, 0.182, 0.182]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.556
      ingress_rate_m3ps: 0.00241
      ingress_limit_m3: 0.551
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3483.4, last_known_east_m: 3292.2, last_known_depth_m: 457.0, depth_std_m: 30.0,
      time_since_contact_s: 14392.0, cruise_speed_mps: 1.0278, heading_deg: 228.7, heading_std_deg: 17.6}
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
    n_targets: 1
- id: test-fleet-030
  seed: 300030
  tags: [caribbean, deep, neutral, long_contact, devices-1, targets-3]
  scenario:
    name: gen-300030
    description: 'Drawn by the scenario generator (generator) with seed 300030: caribbean, teos10_xyz
      density, a dive to 207 m over 4551 m of water, 2.25 h since contact.'
    host_ship: {lat_deg: 19.2149, lon_deg: -85.7729}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.1, from_deg: 74.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.22, period_s: 2.2, toward_deg: 254.0, wavelength_m: null}
      - {height_m: 0.51, period_s: 8.5, toward_deg: 280.3, wavelength_m: null}
      current:
        speed_mps: 0.742
        toward_deg: 295.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.885, 0.783, 0.615, 0.304, 0.109, 0.038, 0.032, 0.032]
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
      ingress_rate_m3ps: 0.00089
      ingress_limit_m3: 0.354
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1804.1, last_known_east_m: -289.9, last_known_depth_m: 207.0, depth_std_m: 40.0,
      time_since_contact_s: 8114.0, cruise_speed_mps: 1.0278, heading_deg: 128.8, heading_std_deg: 40.8}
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
    devices: [rov]
    n_targets: 3
- id: test-fleet-031
  seed: 300031
  tags: [caribbean, deep, neutral, devices-2, targets-1]
  scenario:
    name: gen-300031
    description: 'Drawn by the scenario generator (generator) with seed 300031: caribbean, teos10 density,
      a dive to 52 m over 4383 m of water, 0.34 h since contact.'
    host_ship: {lat_deg: 21.0746, lon_deg: -84.7858}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.0, from_deg: 65.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.98, period_s: 6.5, toward_deg: 245.0, wavelength_m: null}
      - {height_m: 1.56, period_s: 9.8, toward_deg: 280.0, wavelength_m: null}
      current:
        speed_mps: 0.594
        toward_deg: 271.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.817, 0.67, 0.454, 0.16, 0.059, 0.046, 0.046, 0.046]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.631
      ingress_rate_m3ps: 0.00499
      ingress_limit_m3: 0.285
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2739.3, last_known_east_m: 345.8, last_known_depth_m: 52.0, depth_std_m: 17.0,
      time_since_contact_s: 1240.0, cruise_speed_mps: 1.0278, heading_deg: 347.4, heading_std_deg: 36.8}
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
    devices: [sonar, rov]
    n_targets: 1
- id: test-fleet-032
  seed: 300032
  tags: [caribbean, shallow, devices-1, targets-2]
  scenario:
    name: gen-300032
    description: 'Drawn by the scenario generator (generator) with seed 300032: caribbean, teos10_xyz
      density, a dive to 158 m over 595 m of water, 0.23 h since contact.'
    host_ship: {lat_deg: 10.2934, lon_deg: -60.0157}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.4, from_deg: 93.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.1, period_s: 4.9, toward_deg: 273.4, wavelength_m: null}
      - {height_m: 1.1, period_s: 7.9, toward_deg: 291.8, wavelength_m: null}
      current:
        speed_mps: 0.537
        toward_deg: 298.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.915, 0.84, 0.711, 0.46, 0.281, 0.202, 0.193, 0.193]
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
      ingress_rate_m3ps: 0.00673
      ingress_limit_m3: 0.924
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -4166.6, last_known_east_m: 2263.0, last_known_depth_m: 158.0, depth_std_m: 18.0,
      time_since_contact_s: 820.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 10.4}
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
    n_targets: 2
- id: test-fleet-033
  seed: 300033
  tags: [ionian, mid, devices-2, targets-3]
  scenario:
    name: gen-300033
    description: 'Drawn by the scenario generator (generator) with seed 300033: ionian, paper density,
      a dive to 663 m over 2689 m of water, 0.85 h since contact.'
    host_ship: {lat_deg: 38.6746, lon_deg: 18.369}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.8, from_deg: 70.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.62, period_s: 7.6, toward_deg: 250.4, wavelength_m: null}
      - {height_m: 0.51, period_s: 6.4, toward_deg: 120.2, wavelength_m: null}
      current:
        speed_mps: 0.396
        toward_deg: 284.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.655, 0.438, 0.214, 0.076, 0.067, 0.067, 0.067, 0.067]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.618
      ingress_rate_m3ps: 0.00773
      ingress_limit_m3: 0.796
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1399.1, last_known_east_m: -4661.4, last_known_depth_m: 663.0, depth_std_m: 29.0,
      time_since_contact_s: 3064.0, cruise_speed_mps: 1.0278, heading_deg: 226.4, heading_std_deg: 38.0}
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
    n_targets: 3
- id: test-fleet-034
  seed: 300034
  tags: [caribbean, shallow, slope, long_contact, devices-3, targets-3]
  scenario:
    name: gen-300034
    description: 'Drawn by the scenario generator (generator) with seed 300034: caribbean, teos10_xyz
      density, a dive to 358 m over 827 m of water, 2.35 h since contact.'
    host_ship: {lat_deg: 9.4978, lon_deg: -82.1488}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.4, from_deg: 80.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.81, period_s: 8.3, toward_deg: 260.6, wavelength_m: null}
      - {height_m: 1.78, period_s: 11.2, toward_deg: 250.1, wavelength_m: null}
      current:
        speed_mps: 0.399
        toward_deg: 290.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.843, 0.713, 0.518, 0.231, 0.118, 0.099, 0.099, 0.099]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.596
      ingress_rate_m3ps: 0.00221
      ingress_limit_m3: 0.244
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 466.2, last_known_east_m: -3925.0, last_known_depth_m: 358.0, depth_std_m: 14.0,
      time_since_contact_s: 8450.0, cruise_speed_mps: 1.0278, heading_deg: 148.3, heading_std_deg: 10.4}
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
- id: test-fleet-035
  seed: 300035
  tags: [caribbean, deep, slope, devices-2, targets-1]
  scenario:
    name: gen-300035
    description: 'Drawn by the scenario generator (generator) with seed 300035: caribbean, teos10_xyz
      density, a dive to 367 m over 5385 m of water, 1.56 h since contact.'
    host_ship: {lat_deg: 19.4985, lon_deg: -76.9377}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.3, from_deg: 99.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.32, period_s: 7.6, toward_deg: 279.1, wavelength_m: null}
      - {height_m: 1.69, period_s: 7.3, toward_deg: 285.5, wavelength_m: null}
      current:
        speed_mps: 0.639
        toward_deg: 273.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.869, 0.756, 0.574, 0.263, 0.094, 0.047, 0.044, 0.044]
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
      ingress_rate_m3ps: 0.0095
      ingress_limit_m3: 0.682
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2932.0, last_known_east_m: 3275.6, last_known_depth_m: 367.0, depth_std_m: 10.0,
      time_since_contact_s: 5633.0, cruise_speed_mps: 1.0278, heading_deg: 11.2, heading_std_deg: 36.8}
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
    devices: [sonar, rov]
    n_targets: 1
- id: test-fleet-036
  seed: 300036
  tags: [caribbean, mid, slope, long_contact, devices-3, targets-2]
  scenario:
    name: gen-300036
    description: 'Drawn by the scenario generator (generator) with seed 300036: caribbean, teos10 density,
      a dive to 307 m over 1719 m of water, 3.40 h since contact.'
    host_ship: {lat_deg: 18.5611, lon_deg: -84.3542}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.0, from_deg: 60.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.9, period_s: 4.6, toward_deg: 240.4, wavelength_m: null}
      - {height_m: 2.08, period_s: 8.9, toward_deg: 278.5, wavelength_m: null}
      current:
        speed_mps: 0.299
        toward_deg: 242.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.891, 0.795, 0.633, 0.328, 0.127, 0.048, 0.041, 0.041]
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
      ingress_rate_m3ps: 0.00628
      ingress_limit_m3: 0.539
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1908.2, last_known_east_m: 381.2, last_known_depth_m: 307.0, depth_std_m: 26.0,
      time_since_contact_s: 12254.0, cruise_speed_mps: 1.0278, heading_deg: 263.6, heading_std_deg: 21.4}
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
    devices: [auv, sonar, rov]
    n_targets: 2
- id: test-fleet-037
  seed: 300037
  tags: [caribbean, mid, long_contact, devices-3, targets-1]
  scenario:
    name: gen-300037
    description: 'Drawn by the scenario generator (generator) with seed 300037: caribbean, teos10_xyz
      density, a dive to 325 m over 2712 m of water, 2.08 h since contact.'
    host_ship: {lat_deg: 11.5156, lon_deg: -81.9587}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.4, from_deg: 69.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.7, period_s: 3.8, toward_deg: 249.3, wavelength_m: null}
      - {height_m: 1.86, period_s: 11.8, toward_deg: 269.7, wavelength_m: null}
      current:
        speed_mps: 0.295
        toward_deg: 306.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.938, 0.88, 0.776, 0.535, 0.298, 0.116, 0.057, 0.053]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.636
      ingress_rate_m3ps: 0.00232
      ingress_limit_m3: 0.816
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3070.2, last_known_east_m: -1734.2, last_known_depth_m: 325.0, depth_std_m: 16.0,
      time_since_contact_s: 7472.0, cruise_speed_mps: 1.0278, heading_deg: 74.9, heading_std_deg: 37.9}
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
    n_targets: 1
- id: test-fleet-038
  seed: 300039
  tags: [caribbean, deep, neutral, devices-2, targets-2]
  scenario:
    name: gen-300039
    description: 'Drawn by the scenario generator (generator) with seed 300039: caribbean, teos10 density,
      a dive to 339 m over 5430 m of water, 0.30 h since contact.'
    host_ship: {lat_deg: 20.6878, lon_deg: -65.5138}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.2, from_deg: 65.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.1, period_s: 6.9, toward_deg: 245.5, wavelength_m: null}
      - {height_m: 2.16, period_s: 9.2, toward_deg: 277.1, wavelength_m: null}
      current:
        speed_mps: 0.303
        toward_deg: 299.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.907, 0.825, 0.688, 0.429, 0.259, 0.192, 0.186, 0.185]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.583
      ingress_rate_m3ps: 0.00361
      ingress_limit_m3: 0.182
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -4575.6, last_known_east_m: 1892.4, last_known_depth_m: 339.0, depth_std_m: 15.0,
      time_since_contact_s: 1096.0, cruise_speed_mps: 1.0278, heading_deg: 105.7, heading_std_deg: 22.4}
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
    devices: [sonar, auv]
    n_targets: 2
- id: test-fleet-039
  seed: 300040
  tags: [ionian, deep, neutral, devices-3, targets-3]
  scenario:
    name: gen-300040
    description: 'Drawn by the scenario generator (generator) with seed 300040: ionian, teos10_xyz density,
      a dive to 819 m over 3962 m of water, 1.37 h since contact.'
    host_ship: {lat_deg: 36.2312, lon_deg: 21.1644}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.6, from_deg: 293.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.83, period_s: 6.2, toward_deg: 113.0, wavelength_m: null}
      - {height_m: 0.09, period_s: 8.0, toward_deg: 276.1, wavelength_m: null}
      current:
        speed_mps: 0.362
        toward_deg: 132.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.893, 0.799, 0.643, 0.353, 0.168, 0.101, 0.095, 0.095]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.546
      ingress_rate_m3ps: 0.00368
      ingress_limit_m3: 0.197
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -172.4, last_known_east_m: -4002.4, last_known_depth_m: 819.0, depth_std_m: 10.0,
      time_since_contact_s: 4948.0, cruise_speed_mps: 1.0278, heading_deg: 335.8, heading_std_deg: 43.0}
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
    devices: [sonar, auv, rov]
    n_targets: 3
- id: test-fleet-040
  seed: 300041
  tags: [ionian, shallow, devices-3, targets-2]
  scenario:
    name: gen-300041
    description: 'Drawn by the scenario generator (generator) with seed 300041: ionian, teos10 density,
      a dive to 77 m over 635 m of water, 0.31 h since contact.'
    host_ship: {lat_deg: 39.9065, lon_deg: 19.305}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.6, from_deg: 259.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.49, period_s: 6.0, toward_deg: 79.4, wavelength_m: null}
      - {height_m: 0.34, period_s: 5.7, toward_deg: 266.9, wavelength_m: null}
      current:
        speed_mps: 0.371
        toward_deg: 64.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.86, 0.744, 0.568, 0.304, 0.196, 0.177, 0.176, 0.176]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.542
      ingress_rate_m3ps: 0.000624
      ingress_limit_m3: 0.232
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -244.9, last_known_east_m: 3418.8, last_known_depth_m: 77.0, depth_std_m: 24.0,
      time_since_contact_s: 1129.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 22.2}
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
- id: test-fleet-041
  seed: 300043
  tags: [ionian, mid, devices-1, targets-1]
  scenario:
    name: gen-300043
    description: 'Drawn by the scenario generator (generator) with seed 300043: ionian, teos10 density,
      a dive to 98 m over 2920 m of water, 0.62 h since contact.'
    host_ship: {lat_deg: 37.3363, lon_deg: 17.6841}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 13.0, from_deg: 146.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.15, period_s: 4.4, toward_deg: 326.9, wavelength_m: null}
      - {height_m: 0.59, period_s: 7.9, toward_deg: 145.0, wavelength_m: null}
      current:
        speed_mps: 0.179
        toward_deg: 70.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.92, 0.847, 0.723, 0.472, 0.285, 0.195, 0.182, 0.182]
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
      ingress_rate_m3ps: 0.000634
      ingress_limit_m3: 0.271
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2590.2, last_known_east_m: 3508.6, last_known_depth_m: 98.0, depth_std_m: 33.0,
      time_since_contact_s: 2231.0, cruise_speed_mps: 1.0278, heading_deg: 29.1, heading_std_deg: 43.8}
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
    n_targets: 1
- id: test-fleet-042
  seed: 300044
  tags: [ionian, deep, long_contact, devices-1, targets-3]
  scenario:
    name: gen-300044
    description: 'Drawn by the scenario generator (generator) with seed 300044: ionian, teos10 density,
      a dive to 534 m over 3516 m of water, 4.03 h since contact.'
    host_ship: {lat_deg: 36.4811, lon_deg: 18.955}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.3, from_deg: 358.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.15, period_s: 1.6, toward_deg: 178.8, wavelength_m: null}
      - {height_m: 1.06, period_s: 6.3, toward_deg: 165.4, wavelength_m: null}
      current:
        speed_mps: 0.095
        toward_deg: 133.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.889, 0.791, 0.629, 0.327, 0.136, 0.066, 0.06, 0.06]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.593
      ingress_rate_m3ps: 0.00373
      ingress_limit_m3: 0.88
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -246.5, last_known_east_m: -400.5, last_known_depth_m: 534.0, depth_std_m: 15.0,
      time_since_contact_s: 14503.0, cruise_speed_mps: 1.0278, heading_deg: 272.9, heading_std_deg: 31.9}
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
    devices: [sonar]
    n_targets: 3
- id: test-fleet-043
  seed: 300045
  tags: [ionian, mid, neutral, devices-2, targets-1]
  scenario:
    name: gen-300045
    description: 'Drawn by the scenario generator (generator) with seed 300045: ionian, paper density,
      a dive to 83 m over 1621 m of water, 0.12 h since contact.'
    host_ship: {lat_deg: 36.9945, lon_deg: 21.2846}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 13.8, from_deg: 15.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.91, period_s: 8.0, toward_deg: 195.6, wavelength_m: null}
      - {height_m: 1.37, period_s: 5.1, toward_deg: 162.8, wavelength_m: null}
      current:
        speed_mps: 0.254
        toward_deg: 68.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.722, 0.531, 0.31, 0.132, 0.111, 0.111, 0.111, 0.111]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.609
      ingress_rate_m3ps: 0.000563
      ingress_limit_m3: 0.093
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3652.1, last_known_east_m: 1706.8, last_known_depth_m: 83.0, depth_std_m: 11.0,
      time_since_contact_s: 422.0, cruise_speed_mps: 1.0278, heading_deg: 17.6, heading_std_deg: 25.7}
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
- id: test-fleet-044
  seed: 300048
  tags: [ionian, mid, devices-3, targets-1]
  scenario:
    name: gen-300048
    description: 'Drawn by the scenario generator (generator) with seed 300048: ionian, teos10_xyz density,
      a dive to 128 m over 1339 m of water, 0.10 h since contact.'
    host_ship: {lat_deg: 39.1295, lon_deg: 18.6252}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.8, from_deg: 187.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.55, period_s: 3.5, toward_deg: 7.3, wavelength_m: null}
      - {height_m: 0.37, period_s: 6.2, toward_deg: 187.3, wavelength_m: null}
      current:
        speed_mps: 0.085
        toward_deg: 246.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.726, 0.537, 0.316, 0.137, 0.116, 0.115, 0.115, 0.115]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.583
      ingress_rate_m3ps: 0.000666
      ingress_limit_m3: 0.657
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -755.7, last_known_east_m: 2059.4, last_known_depth_m: 128.0, depth_std_m: 11.0,
      time_since_contact_s: 351.0, cruise_speed_mps: 1.0278, heading_deg: 205.0, heading_std_deg: 24.1}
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
    n_targets: 1
- id: test-fleet-045
  seed: 300052
  tags: [ionian, deep, devices-1, targets-2]
  scenario:
    name: gen-300052
    description: 'Drawn by the scenario generator (generator) with seed 300052: ionian, teos10_xyz density,
      a dive to 147 m over 3614 m of water, 1.91 h since contact.'
    host_ship: {lat_deg: 36.7333, lon_deg: 18.5919}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 3.3, from_deg: 138.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.19, period_s: 2.1, toward_deg: 318.4, wavelength_m: null}
      - {height_m: 0.17, period_s: 5.8, toward_deg: 18.8, wavelength_m: null}
      current:
        speed_mps: 0.397
        toward_deg: 198.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.883, 0.783, 0.626, 0.367, 0.238, 0.207, 0.205, 0.205]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.507
      ingress_rate_m3ps: 0.0024
      ingress_limit_m3: 0.784
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -253.7, last_known_east_m: -2666.8, last_known_depth_m: 147.0, depth_std_m: 31.0,
      time_since_contact_s: 6886.0, cruise_speed_mps: 1.0278, heading_deg: 188.5, heading_std_deg: 32.1}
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
- id: test-fleet-046
  seed: 300068
  tags: [ionian, shallow, slope, devices-2, targets-3]
  scenario:
    name: gen-300068
    description: 'Drawn by the scenario generator (generator) with seed 300068: ionian, paper density,
      a dive to 169 m over 320 m of water, 1.68 h since contact.'
    host_ship: {lat_deg: 36.5242, lon_deg: 15.3735}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.8, from_deg: 72.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.96, period_s: 4.4, toward_deg: 252.8, wavelength_m: null}
      - {height_m: 0.57, period_s: 7.2, toward_deg: 171.9, wavelength_m: null}
      current:
        speed_mps: 0.079
        toward_deg: 16.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.696, 0.504, 0.308, 0.188, 0.18, 0.18, 0.18, 0.18]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.645
      ingress_rate_m3ps: 0.00377
      ingress_limit_m3: 0.578
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1731.1, last_known_east_m: -1393.0, last_known_depth_m: 169.0, depth_std_m: 22.0,
      time_since_contact_s: 6048.0, cruise_speed_mps: 1.0278, heading_deg: 102.6, heading_std_deg: 39.3}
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
    n_targets: 3
- id: test-fleet-047
  seed: 300075
  tags: [ionian, shallow, devices-1, targets-1]
  scenario:
    name: gen-300075
    description: 'Drawn by the scenario generator (generator) with seed 300075: ionian, teos10 density,
      a dive to 99 m over 557 m of water, 0.44 h since contact.'
    host_ship: {lat_deg: 39.364, lon_deg: 15.7846}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 2.1, from_deg: 247.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.07, period_s: 1.2, toward_deg: 67.0, wavelength_m: null}
      - {height_m: 0.51, period_s: 7.9, toward_deg: 66.1, wavelength_m: null}
      current:
        speed_mps: 0.339
        toward_deg: 169.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.817, 0.677, 0.488, 0.276, 0.227, 0.223, 0.223, 0.223]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.591
      ingress_rate_m3ps: 0.00595
      ingress_limit_m3: 0.558
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1469.5, last_known_east_m: 3303.2, last_known_depth_m: 99.0, depth_std_m: 31.0,
      time_since_contact_s: 1572.0, cruise_speed_mps: 1.0278, heading_deg: 334.3, heading_std_deg: 26.0}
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
    n_targets: 1
- id: test-fleet-048
  seed: 300077
  tags: [caribbean, shallow, slope, devices-2, targets-1]
  scenario:
    name: gen-300077
    description: 'Drawn by the scenario generator (generator) with seed 300077: caribbean, teos10 density,
      a dive to 256 m over 623 m of water, 1.66 h since contact.'
    host_ship: {lat_deg: 12.1026, lon_deg: -66.8693}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.4, from_deg: 60.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.34, period_s: 7.6, toward_deg: 240.7, wavelength_m: null}
      - {height_m: 1.44, period_s: 7.8, toward_deg: 247.6, wavelength_m: null}
      current:
        speed_mps: 0.933
        toward_deg: 303.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.941, 0.886, 0.788, 0.568, 0.364, 0.22, 0.181, 0.179]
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
      ingress_rate_m3ps: 0.00292
      ingress_limit_m3: 0.723
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1060.0, last_known_east_m: 2629.7, last_known_depth_m: 256.0, depth_std_m: 10.0,
      time_since_contact_s: 5987.0, cruise_speed_mps: 1.0278, heading_deg: 2.2, heading_std_deg: 25.3}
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
    devices: [auv, rov]
    n_targets: 1
- id: test-fleet-049
  seed: 300119
  tags: [caribbean, shallow, slope, long_contact, devices-1, targets-1]
  scenario:
    name: gen-300119
    description: 'Drawn by the scenario generator (generator) with seed 300119: caribbean, teos10 density,
      a dive to 112 m over 570 m of water, 2.15 h since contact.'
    host_ship: {lat_deg: 21.027, lon_deg: -70.7008}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.1, from_deg: 50.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.36, period_s: 2.7, toward_deg: 230.0, wavelength_m: null}
      - {height_m: 0.93, period_s: 12.0, toward_deg: 264.0, wavelength_m: null}
      current:
        speed_mps: 0.675
        toward_deg: 271.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.911, 0.831, 0.694, 0.424, 0.226, 0.136, 0.124, 0.124]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.602
      ingress_rate_m3ps: 0.0148
      ingress_limit_m3: 0.631
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1067.9, last_known_east_m: -1407.1, last_known_depth_m: 112.0, depth_std_m: 37.0,
      time_since_contact_s: 7757.0, cruise_speed_mps: 1.0278, heading_deg: 132.0, heading_std_deg: 18.9}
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
    devices: [rov]
    n_targets: 1
