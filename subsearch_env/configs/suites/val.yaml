# Frozen benchmark suite 'val', version 1. It never changes once published:
# results name this suite, its version and the code's version; a new draw is a new
# version. Drawn by scripts/make_suites.py with the shipped configs/generator.yaml;
# each entry holds its whole scenario, so later code defaults cannot change it.
# Reproduce one entry: subsearch scenario --seed SEED --out s.yaml [--fleet]
# (with the generator of the code version that drew the suite).
#
# 50 single-device instances from generator seeds 100,000..199,999. Tags at the last known
# position: sea; shallow (< 1000 m), mid, deep (>= 3000 m); slope (seabed gradient >= 0.05);
# neutral (>= 50% of a 300-particle drift at neutral buoyancy); long_contact (>= 2 h since
# contact); the device, or devices-N and targets-K.
suite: val
version: 1
fleet: false
episode_seed: 0
description: '50 single-device instances from generator seeds 100,000..199,999. Tags at the last known
  position: sea; shallow (< 1000 m), mid, deep (>= 3000 m); slope (seabed gradient >= 0.05); neutral (>=
  50% of a 300-particle drift at neutral buoyancy); long_contact (>= 2 h since contact); the device, or
  devices-N and targets-K.'
entries:
- id: val-000
  seed: 100000
  tags: [ionian, deep, auv]
  scenario:
    name: gen-100000
    description: 'Drawn by the scenario generator (generator) with seed 100000: ionian, teos10_xyz density,
      a dive to 993 m over 3606 m of water, 0.09 h since contact.'
    host_ship: {lat_deg: 36.9236, lon_deg: 18.5963}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.6, from_deg: 49.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.06, period_s: 6.5, toward_deg: 229.6, wavelength_m: null}
      - {height_m: 0.03, period_s: 6.2, toward_deg: 152.4, wavelength_m: null}
      current:
        speed_mps: 0.197
        toward_deg: 64.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.888, 0.791, 0.63, 0.337, 0.159, 0.098, 0.093, 0.093]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.571
      ingress_rate_m3ps: 0.0028
      ingress_limit_m3: 0.696
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1724.4, last_known_east_m: -3965.8, last_known_depth_m: 993.0, depth_std_m: 35.0,
      time_since_contact_s: 317.0, cruise_speed_mps: 1.0278, heading_deg: 206.1, heading_std_deg: 17.4}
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
- id: val-001
  seed: 100001
  tags: [caribbean, deep, sonar]
  scenario:
    name: gen-100001
    description: 'Drawn by the scenario generator (generator) with seed 100001: caribbean, teos10 density,
      a dive to 57 m over 4219 m of water, 0.21 h since contact.'
    host_ship: {lat_deg: 17.7012, lon_deg: -72.0318}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.8, from_deg: 50.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.14, period_s: 7.0, toward_deg: 230.6, wavelength_m: null}
      - {height_m: 2.37, period_s: 12.8, toward_deg: 222.6, wavelength_m: null}
      current:
        speed_mps: 0.578
        toward_deg: 303.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.765, 0.589, 0.36, 0.123, 0.076, 0.074, 0.074, 0.074]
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
      ingress_rate_m3ps: 0.00479
      ingress_limit_m3: 0.65
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 921.7, last_known_east_m: 1603.9, last_known_depth_m: 57.0, depth_std_m: 16.0,
      time_since_contact_s: 770.0, cruise_speed_mps: 1.0278, heading_deg: 108.4, heading_std_deg: 28.1}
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
- id: val-002
  seed: 100002
  tags: [caribbean, deep, sonar]
  scenario:
    name: gen-100002
    description: 'Drawn by the scenario generator (generator) with seed 100002: caribbean, teos10 density,
      a dive to 329 m over 3930 m of water, 1.00 h since contact.'
    host_ship: {lat_deg: 13.046, lon_deg: -77.5377}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.5, from_deg: 109.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.94, period_s: 6.3, toward_deg: 289.7, wavelength_m: null}
      - {height_m: 1.1, period_s: 10.3, toward_deg: 298.9, wavelength_m: null}
      current:
        speed_mps: 0.251
        toward_deg: 287.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.881, 0.779, 0.614, 0.332, 0.18, 0.138, 0.135, 0.135]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.608
      ingress_rate_m3ps: 0.00232
      ingress_limit_m3: 0.732
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 406.8, last_known_east_m: 224.1, last_known_depth_m: 329.0, depth_std_m: 22.0,
      time_since_contact_s: 3589.0, cruise_speed_mps: 1.0278, heading_deg: 103.2, heading_std_deg: 19.6}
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
- id: val-003
  seed: 100003
  tags: [ionian, mid, sonar]
  scenario:
    name: gen-100003
    description: 'Drawn by the scenario generator (generator) with seed 100003: ionian, paper density,
      a dive to 297 m over 1274 m of water, 1.39 h since contact.'
    host_ship: {lat_deg: 40.1019, lon_deg: 17.2849}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.6, from_deg: 211.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.29, period_s: 5.1, toward_deg: 31.9, wavelength_m: null}
      - {height_m: 1.17, period_s: 6.2, toward_deg: 244.8, wavelength_m: null}
      current:
        speed_mps: 0.113
        toward_deg: 315.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.889, 0.793, 0.639, 0.376, 0.235, 0.195, 0.193, 0.193]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.664
      ingress_rate_m3ps: 0.000882
      ingress_limit_m3: 0.698
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1901.2, last_known_east_m: 3353.6, last_known_depth_m: 297.0, depth_std_m: 25.0,
      time_since_contact_s: 5021.0, cruise_speed_mps: 1.0278, heading_deg: 193.5, heading_std_deg: 37.0}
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
- id: val-004
  seed: 100004
  tags: [ionian, deep, auv]
  scenario:
    name: gen-100004
    description: 'Drawn by the scenario generator (generator) with seed 100004: ionian, teos10 density,
      a dive to 64 m over 3019 m of water, 0.19 h since contact.'
    host_ship: {lat_deg: 38.3238, lon_deg: 18.444}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 13.9, from_deg: 185.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.56, period_s: 5.2, toward_deg: 5.6, wavelength_m: null}
      - {height_m: 0.65, period_s: 5.2, toward_deg: 19.1, wavelength_m: null}
      current:
        speed_mps: 0.209
        toward_deg: 343.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.678, 0.469, 0.245, 0.096, 0.084, 0.084, 0.084, 0.084]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.522
      ingress_rate_m3ps: 0.00238
      ingress_limit_m3: 0.726
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -673.8, last_known_east_m: -938.2, last_known_depth_m: 64.0, depth_std_m: 29.0,
      time_since_contact_s: 701.0, cruise_speed_mps: 1.0278, heading_deg: 306.1, heading_std_deg: 41.0}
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
- id: val-005
  seed: 100005
  tags: [caribbean, mid, slope, sonar]
  scenario:
    name: gen-100005
    description: 'Drawn by the scenario generator (generator) with seed 100005: caribbean, teos10 density,
      a dive to 55 m over 1404 m of water, 0.91 h since contact.'
    host_ship: {lat_deg: 11.7957, lon_deg: -73.291}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.2, from_deg: 89.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.89, period_s: 6.4, toward_deg: 269.1, wavelength_m: null}
      - {height_m: 2.21, period_s: 9.8, toward_deg: 246.0, wavelength_m: null}
      current:
        speed_mps: 0.323
        toward_deg: 274.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.884, 0.782, 0.615, 0.309, 0.12, 0.055, 0.05, 0.05]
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
      ingress_rate_m3ps: 0.0137
      ingress_limit_m3: 0.539
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1793.3, last_known_east_m: -4299.0, last_known_depth_m: 55.0, depth_std_m: 23.0,
      time_since_contact_s: 3277.0, cruise_speed_mps: 1.0278, heading_deg: 165.7, heading_std_deg: 38.3}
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
- id: val-006
  seed: 100006
  tags: [caribbean, deep, neutral, auv]
  scenario:
    name: gen-100006
    description: 'Drawn by the scenario generator (generator) with seed 100006: caribbean, teos10 density,
      a dive to 93 m over 4433 m of water, 0.48 h since contact.'
    host_ship: {lat_deg: 18.6237, lon_deg: -85.9506}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.7, from_deg: 64.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.27, period_s: 2.4, toward_deg: 244.8, wavelength_m: null}
      - {height_m: 2.21, period_s: 7.6, toward_deg: 276.1, wavelength_m: null}
      current:
        speed_mps: 0.934
        toward_deg: 243.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.945, 0.893, 0.799, 0.582, 0.367, 0.199, 0.142, 0.138]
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
      ingress_rate_m3ps: 0.0152
      ingress_limit_m3: 0.131
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -3207.7, last_known_east_m: 659.4, last_known_depth_m: 93.0, depth_std_m: 32.0,
      time_since_contact_s: 1745.0, cruise_speed_mps: 1.0278, heading_deg: 283.6, heading_std_deg: 27.8}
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
- id: val-007
  seed: 100007
  tags: [ionian, mid, sonar]
  scenario:
    name: gen-100007
    description: 'Drawn by the scenario generator (generator) with seed 100007: ionian, paper density,
      a dive to 60 m over 1981 m of water, 0.14 h since contact.'
    host_ship: {lat_deg: 37.898, lon_deg: 16.8659}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.0, from_deg: 344.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.46, period_s: 2.9, toward_deg: 164.2, wavelength_m: null}
      - {height_m: 1.22, period_s: 8.8, toward_deg: 124.4, wavelength_m: null}
      current:
        speed_mps: 0.266
        toward_deg: 147.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.712, 0.531, 0.346, 0.234, 0.226, 0.226, 0.226, 0.226]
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
      ingress_rate_m3ps: 0.0087
      ingress_limit_m3: 0.803
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 313.8, last_known_east_m: -2818.2, last_known_depth_m: 60.0, depth_std_m: 16.0,
      time_since_contact_s: 522.0, cruise_speed_mps: 1.0278, heading_deg: 151.6, heading_std_deg: 30.2}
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
- id: val-008
  seed: 100008
  tags: [caribbean, mid, auv]
  scenario:
    name: gen-100008
    description: 'Drawn by the scenario generator (generator) with seed 100008: caribbean, teos10 density,
      a dive to 148 m over 1212 m of water, 0.85 h since contact.'
    host_ship: {lat_deg: 11.0157, lon_deg: -67.4002}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.0, from_deg: 103.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.44, period_s: 3.2, toward_deg: 283.4, wavelength_m: null}
      - {height_m: 0.8, period_s: 8.8, toward_deg: 269.0, wavelength_m: null}
      current:
        speed_mps: 0.231
        toward_deg: 256.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.769, 0.601, 0.388, 0.181, 0.146, 0.144, 0.144, 0.144]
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
      ingress_rate_m3ps: 0.00329
      ingress_limit_m3: 0.937
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1982.9, last_known_east_m: -568.3, last_known_depth_m: 148.0, depth_std_m: 20.0,
      time_since_contact_s: 3074.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 39.2}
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
- id: val-009
  seed: 100009
  tags: [ionian, shallow, auv]
  scenario:
    name: gen-100009
    description: 'Drawn by the scenario generator (generator) with seed 100009: ionian, teos10 density,
      a dive to 86 m over 857 m of water, 0.34 h since contact.'
    host_ship: {lat_deg: 39.9404, lon_deg: 19.0409}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.2, from_deg: 44.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.31, period_s: 7.1, toward_deg: 224.1, wavelength_m: null}
      - {height_m: 0.48, period_s: 7.7, toward_deg: 202.5, wavelength_m: null}
      current:
        speed_mps: 0.338
        toward_deg: 32.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.875, 0.769, 0.603, 0.338, 0.214, 0.186, 0.185, 0.185]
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
      ingress_rate_m3ps: 0.00955
      ingress_limit_m3: 0.478
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -3141.8, last_known_east_m: -3510.7, last_known_depth_m: 86.0, depth_std_m: 14.0,
      time_since_contact_s: 1210.0, cruise_speed_mps: 1.0278, heading_deg: 100.5, heading_std_deg: 21.4}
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
- id: val-010
  seed: 100010
  tags: [caribbean, deep, rov]
  scenario:
    name: gen-100010
    description: 'Drawn by the scenario generator (generator) with seed 100010: caribbean, teos10_xyz
      density, a dive to 621 m over 4869 m of water, 0.16 h since contact.'
    host_ship: {lat_deg: 14.7025, lon_deg: -66.3383}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.3, from_deg: 75.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.73, period_s: 8.2, toward_deg: 255.4, wavelength_m: null}
      - {height_m: 1.73, period_s: 12.6, toward_deg: 293.1, wavelength_m: null}
      current:
        speed_mps: 0.342
        toward_deg: 280.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.846, 0.721, 0.534, 0.269, 0.172, 0.157, 0.157, 0.157]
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
      ingress_rate_m3ps: 0.000603
      ingress_limit_m3: 0.635
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1009.1, last_known_east_m: -594.8, last_known_depth_m: 621.0, depth_std_m: 18.0,
      time_since_contact_s: 582.0, cruise_speed_mps: 1.0278, heading_deg: 167.6, heading_std_deg: 22.2}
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
- id: val-011
  seed: 100011
  tags: [ionian, deep, auv]
  scenario:
    name: gen-100011
    description: 'Drawn by the scenario generator (generator) with seed 100011: ionian, teos10_xyz density,
      a dive to 64 m over 3398 m of water, 0.51 h since contact.'
    host_ship: {lat_deg: 37.6637, lon_deg: 19.5512}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.1, from_deg: 248.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.34, period_s: 2.5, toward_deg: 68.6, wavelength_m: null}
      - {height_m: 0.72, period_s: 8.4, toward_deg: 128.8, wavelength_m: null}
      current:
        speed_mps: 0.164
        toward_deg: 36.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.863, 0.747, 0.569, 0.292, 0.168, 0.142, 0.141, 0.141]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.528
      ingress_rate_m3ps: 0.0195
      ingress_limit_m3: 0.327
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -3709.4, last_known_east_m: -1057.6, last_known_depth_m: 64.0, depth_std_m: 10.0,
      time_since_contact_s: 1840.0, cruise_speed_mps: 1.0278, heading_deg: 198.9, heading_std_deg: 22.1}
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
- id: val-012
  seed: 100012
  tags: [ionian, shallow, rov]
  scenario:
    name: gen-100012
    description: 'Drawn by the scenario generator (generator) with seed 100012: ionian, teos10_xyz density,
      a dive to 334 m over 540 m of water, 1.31 h since contact.'
    host_ship: {lat_deg: 39.1802, lon_deg: 17.2537}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.0, from_deg: 272.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.57, period_s: 3.4, toward_deg: 92.5, wavelength_m: null}
      - {height_m: 1.14, period_s: 7.4, toward_deg: 42.3, wavelength_m: null}
      current:
        speed_mps: 0.121
        toward_deg: 283.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.783, 0.621, 0.409, 0.186, 0.141, 0.138, 0.138, 0.138]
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
      ingress_rate_m3ps: 0.0144
      ingress_limit_m3: 0.965
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -87.0, last_known_east_m: -113.2, last_known_depth_m: 334.0, depth_std_m: 16.0,
      time_since_contact_s: 4724.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 29.6}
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
- id: val-013
  seed: 100013
  tags: [caribbean, deep, neutral, rov]
  scenario:
    name: gen-100013
    description: 'Drawn by the scenario generator (generator) with seed 100013: caribbean, teos10 density,
      a dive to 196 m over 3577 m of water, 0.25 h since contact.'
    host_ship: {lat_deg: 10.7404, lon_deg: -79.655}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.0, from_deg: 61.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.44, period_s: 3.0, toward_deg: 241.8, wavelength_m: null}
      - {height_m: 0.62, period_s: 11.7, toward_deg: 263.9, wavelength_m: null}
      current:
        speed_mps: 0.878
        toward_deg: 280.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.929, 0.864, 0.749, 0.496, 0.272, 0.129, 0.096, 0.094]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.639
      ingress_rate_m3ps: 0.00137
      ingress_limit_m3: 0.094
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 310.0, last_known_east_m: -51.7, last_known_depth_m: 196.0, depth_std_m: 18.0,
      time_since_contact_s: 909.0, cruise_speed_mps: 1.0278, heading_deg: 26.7, heading_std_deg: 44.8}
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
- id: val-014
  seed: 100014
  tags: [ionian, deep, neutral, auv]
  scenario:
    name: gen-100014
    description: 'Drawn by the scenario generator (generator) with seed 100014: ionian, teos10 density,
      a dive to 691 m over 3395 m of water, 0.14 h since contact.'
    host_ship: {lat_deg: 36.6538, lon_deg: 17.6223}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.5, from_deg: 90.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.17, period_s: 4.5, toward_deg: 270.0, wavelength_m: null}
      - {height_m: 0.81, period_s: 7.2, toward_deg: 284.1, wavelength_m: null}
      current:
        speed_mps: 0.354
        toward_deg: 125.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.819, 0.673, 0.46, 0.175, 0.079, 0.067, 0.067, 0.067]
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
      ingress_rate_m3ps: 0.0094
      ingress_limit_m3: 0.237
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 108.4, last_known_east_m: 306.4, last_known_depth_m: 691.0, depth_std_m: 18.0,
      time_since_contact_s: 491.0, cruise_speed_mps: 1.0278, heading_deg: 121.2, heading_std_deg: 34.4}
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
- id: val-015
  seed: 100015
  tags: [ionian, mid, sonar]
  scenario:
    name: gen-100015
    description: 'Drawn by the scenario generator (generator) with seed 100015: ionian, teos10 density,
      a dive to 98 m over 1177 m of water, 0.14 h since contact.'
    host_ship: {lat_deg: 39.2678, lon_deg: 18.5192}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 9.0, from_deg: 338.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.95, period_s: 4.3, toward_deg: 158.9, wavelength_m: null}
      - {height_m: 1.16, period_s: 6.7, toward_deg: 137.4, wavelength_m: null}
      current:
        speed_mps: 0.351
        toward_deg: 344.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.678, 0.48, 0.283, 0.169, 0.163, 0.163, 0.163, 0.163]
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
      ingress_rate_m3ps: 0.00249
      ingress_limit_m3: 0.334
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -920.1, last_known_east_m: 114.3, last_known_depth_m: 98.0, depth_std_m: 25.0,
      time_since_contact_s: 489.0, cruise_speed_mps: 1.0278, heading_deg: 81.0, heading_std_deg: 15.0}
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
- id: val-016
  seed: 100016
  tags: [caribbean, shallow, sonar]
  scenario:
    name: gen-100016
    description: 'Drawn by the scenario generator (generator) with seed 100016: caribbean, teos10 density,
      a dive to 59 m over 857 m of water, 0.44 h since contact.'
    host_ship: {lat_deg: 15.6942, lon_deg: -80.7662}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.5, from_deg: 81.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.57, period_s: 7.6, toward_deg: 261.1, wavelength_m: null}
      - {height_m: 2.49, period_s: 8.7, toward_deg: 220.3, wavelength_m: null}
      current:
        speed_mps: 0.307
        toward_deg: 243.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.832, 0.693, 0.484, 0.179, 0.06, 0.04, 0.039, 0.039]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.653
      ingress_rate_m3ps: 0.006
      ingress_limit_m3: 0.528
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2689.1, last_known_east_m: -3297.0, last_known_depth_m: 59.0, depth_std_m: 29.0,
      time_since_contact_s: 1571.0, cruise_speed_mps: 1.0278, heading_deg: 64.0, heading_std_deg: 43.0}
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
- id: val-017
  seed: 100017
  tags: [caribbean, deep, auv]
  scenario:
    name: gen-100017
    description: 'Drawn by the scenario generator (generator) with seed 100017: caribbean, teos10 density,
      a dive to 713 m over 5051 m of water, 1.12 h since contact.'
    host_ship: {lat_deg: 17.7216, lon_deg: -84.9301}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.5, from_deg: 71.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.39, period_s: 2.9, toward_deg: 251.8, wavelength_m: null}
      - {height_m: 2.24, period_s: 9.8, toward_deg: 245.1, wavelength_m: null}
      current:
        speed_mps: 0.413
        toward_deg: 283.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.924, 0.854, 0.732, 0.475, 0.261, 0.139, 0.116, 0.115]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.603
      ingress_rate_m3ps: 0.0158
      ingress_limit_m3: 0.682
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1558.2, last_known_east_m: 713.5, last_known_depth_m: 713.0, depth_std_m: 24.0,
      time_since_contact_s: 4042.0, cruise_speed_mps: 1.0278, heading_deg: 238.2, heading_std_deg: 19.4}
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
- id: val-018
  seed: 100019
  tags: [ionian, mid, long_contact, rov]
  scenario:
    name: gen-100019
    description: 'Drawn by the scenario generator (generator) with seed 100019: ionian, teos10 density,
      a dive to 403 m over 1144 m of water, 4.36 h since contact.'
    host_ship: {lat_deg: 38.9519, lon_deg: 19.494}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 3.4, from_deg: 294.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.21, period_s: 2.2, toward_deg: 114.1, wavelength_m: null}
      - {height_m: 1.23, period_s: 6.6, toward_deg: 178.0, wavelength_m: null}
      current:
        speed_mps: 0.097
        toward_deg: 127.4
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.915, 0.839, 0.707, 0.439, 0.234, 0.132, 0.117, 0.116]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.576
      ingress_rate_m3ps: 0.00475
      ingress_limit_m3: 0.554
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 394.9, last_known_east_m: -2881.8, last_known_depth_m: 403.0, depth_std_m: 38.0,
      time_since_contact_s: 15704.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 18.4}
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
- id: val-019
  seed: 100021
  tags: [caribbean, shallow, slope, auv]
  scenario:
    name: gen-100021
    description: 'Drawn by the scenario generator (generator) with seed 100021: caribbean, teos10_xyz
      density, a dive to 99 m over 396 m of water, 0.43 h since contact.'
    host_ship: {lat_deg: 20.3713, lon_deg: -86.8402}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.4, from_deg: 88.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.09, period_s: 5.1, toward_deg: 268.8, wavelength_m: null}
      - {height_m: 1.18, period_s: 9.6, toward_deg: 258.5, wavelength_m: null}
      current:
        speed_mps: 0.522
        toward_deg: 297.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.839, 0.708, 0.514, 0.242, 0.144, 0.13, 0.13, 0.13]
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
      ingress_rate_m3ps: 0.0103
      ingress_limit_m3: 0.94
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 88.4, last_known_east_m: 478.4, last_known_depth_m: 99.0, depth_std_m: 36.0,
      time_since_contact_s: 1536.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 35.8}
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
- id: val-020
  seed: 100023
  tags: [ionian, mid, slope, auv]
  scenario:
    name: gen-100023
    description: 'Drawn by the scenario generator (generator) with seed 100023: ionian, teos10_xyz density,
      a dive to 210 m over 1166 m of water, 0.15 h since contact.'
    host_ship: {lat_deg: 38.6885, lon_deg: 15.4984}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 1.7, from_deg: 262.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.06, period_s: 1.2, toward_deg: 82.1, wavelength_m: null}
      - {height_m: 0.71, period_s: 8.7, toward_deg: 66.7, wavelength_m: null}
      current:
        speed_mps: 0.299
        toward_deg: 263.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.772, 0.601, 0.376, 0.138, 0.088, 0.085, 0.085, 0.085]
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
      ingress_rate_m3ps: 0.00793
      ingress_limit_m3: 0.374
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 827.3, last_known_east_m: -418.5, last_known_depth_m: 210.0, depth_std_m: 17.0,
      time_since_contact_s: 528.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 40.3}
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
- id: val-021
  seed: 100027
  tags: [ionian, mid, neutral, long_contact, rov]
  scenario:
    name: gen-100027
    description: 'Drawn by the scenario generator (generator) with seed 100027: ionian, paper density,
      a dive to 87 m over 1880 m of water, 5.32 h since contact.'
    host_ship: {lat_deg: 38.9684, lon_deg: 18.6022}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.4, from_deg: 193.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.46, period_s: 2.9, toward_deg: 13.5, wavelength_m: null}
      - {height_m: 0.57, period_s: 8.0, toward_deg: 272.6, wavelength_m: null}
      current:
        speed_mps: 0.095
        toward_deg: 253.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.855, 0.733, 0.543, 0.248, 0.114, 0.086, 0.085, 0.085]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.641
      ingress_rate_m3ps: 0.00126
      ingress_limit_m3: 0.051
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3738.7, last_known_east_m: -2729.5, last_known_depth_m: 87.0, depth_std_m: 20.0,
      time_since_contact_s: 19167.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 24.5}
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
- id: val-022
  seed: 100029
  tags: [ionian, shallow, auv]
  scenario:
    name: gen-100029
    description: 'Drawn by the scenario generator (generator) with seed 100029: ionian, paper density,
      a dive to 67 m over 230 m of water, 0.15 h since contact.'
    host_ship: {lat_deg: 40.1612, lon_deg: 16.8259}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.9, from_deg: 35.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.61, period_s: 3.2, toward_deg: 215.6, wavelength_m: null}
      - {height_m: 0.23, period_s: 7.8, toward_deg: 33.9, wavelength_m: null}
      current:
        speed_mps: 0.149
        toward_deg: 332.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.887, 0.789, 0.633, 0.37, 0.23, 0.193, 0.191, 0.191]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.653
      ingress_rate_m3ps: 0.00501
      ingress_limit_m3: 0.401
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -337.1, last_known_east_m: 156.2, last_known_depth_m: 67.0, depth_std_m: 15.0,
      time_since_contact_s: 553.0, cruise_speed_mps: 1.0278, heading_deg: 299.4, heading_std_deg: 40.2}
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
- id: val-023
  seed: 100030
  tags: [ionian, mid, neutral, auv]
  scenario:
    name: gen-100030
    description: 'Drawn by the scenario generator (generator) with seed 100030: ionian, teos10 density,
      a dive to 972 m over 2032 m of water, 0.10 h since contact.'
    host_ship: {lat_deg: 38.4492, lon_deg: 19.7594}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.7, from_deg: 315.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.61, period_s: 3.6, toward_deg: 135.9, wavelength_m: null}
      - {height_m: 1.11, period_s: 6.8, toward_deg: 267.1, wavelength_m: null}
      current:
        speed_mps: 0.386
        toward_deg: 44.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.87, 0.758, 0.579, 0.272, 0.108, 0.062, 0.059, 0.059]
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
      ingress_rate_m3ps: 0.0114
      ingress_limit_m3: 0.143
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1021.0, last_known_east_m: -696.4, last_known_depth_m: 972.0, depth_std_m: 20.0,
      time_since_contact_s: 357.0, cruise_speed_mps: 1.0278, heading_deg: 256.8, heading_std_deg: 20.9}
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
- id: val-024
  seed: 100031
  tags: [caribbean, mid, rov]
  scenario:
    name: gen-100031
    description: 'Drawn by the scenario generator (generator) with seed 100031: caribbean, teos10 density,
      a dive to 132 m over 2473 m of water, 0.75 h since contact.'
    host_ship: {lat_deg: 12.3698, lon_deg: -60.342}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.4, from_deg: 87.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.82, period_s: 8.3, toward_deg: 267.4, wavelength_m: null}
      - {height_m: 2.06, period_s: 7.6, toward_deg: 257.5, wavelength_m: null}
      current:
        speed_mps: 0.889
        toward_deg: 243.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.938, 0.879, 0.774, 0.53, 0.289, 0.104, 0.042, 0.038]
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
      ingress_rate_m3ps: 0.00159
      ingress_limit_m3: 0.937
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -712.9, last_known_east_m: 54.9, last_known_depth_m: 132.0, depth_std_m: 24.0,
      time_since_contact_s: 2705.0, cruise_speed_mps: 1.0278, heading_deg: 233.5, heading_std_deg: 33.4}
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
- id: val-025
  seed: 100032
  tags: [ionian, deep, neutral, auv]
  scenario:
    name: gen-100032
    description: 'Drawn by the scenario generator (generator) with seed 100032: ionian, teos10 density,
      a dive to 556 m over 3368 m of water, 0.66 h since contact.'
    host_ship: {lat_deg: 36.3983, lon_deg: 17.1184}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.5, from_deg: 259.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.05, period_s: 6.5, toward_deg: 79.4, wavelength_m: null}
      - {height_m: 0.47, period_s: 8.2, toward_deg: 318.9, wavelength_m: null}
      current:
        speed_mps: 0.313
        toward_deg: 12.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.716, 0.529, 0.325, 0.18, 0.168, 0.168, 0.168, 0.168]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.562
      ingress_rate_m3ps: 0.000567
      ingress_limit_m3: 0.17
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2066.9, last_known_east_m: -2966.1, last_known_depth_m: 556.0, depth_std_m: 10.0,
      time_since_contact_s: 2367.0, cruise_speed_mps: 1.0278, heading_deg: 101.7, heading_std_deg: 19.4}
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
- id: val-026
  seed: 100033
  tags: [ionian, mid, long_contact, auv]
  scenario:
    name: gen-100033
    description: 'Drawn by the scenario generator (generator) with seed 100033: ionian, paper density,
      a dive to 479 m over 1320 m of water, 3.94 h since contact.'
    host_ship: {lat_deg: 39.2608, lon_deg: 19.7238}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.4, from_deg: 186.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.52, period_s: 7.5, toward_deg: 6.6, wavelength_m: null}
      - {height_m: 0.51, period_s: 7.5, toward_deg: 3.6, wavelength_m: null}
      current:
        speed_mps: 0.359
        toward_deg: 314.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.907, 0.824, 0.685, 0.419, 0.239, 0.166, 0.159, 0.159]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.666
      ingress_rate_m3ps: 0.0083
      ingress_limit_m3: 0.892
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -984.8, last_known_east_m: 1775.7, last_known_depth_m: 479.0, depth_std_m: 19.0,
      time_since_contact_s: 14185.0, cruise_speed_mps: 1.0278, heading_deg: 253.4, heading_std_deg: 19.1}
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
- id: val-027
  seed: 100034
  tags: [caribbean, deep, neutral, auv]
  scenario:
    name: gen-100034
    description: 'Drawn by the scenario generator (generator) with seed 100034: caribbean, teos10 density,
      a dive to 445 m over 3341 m of water, 0.16 h since contact.'
    host_ship: {lat_deg: 15.2318, lon_deg: -75.7845}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.1, from_deg: 93.8, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.72, period_s: 4.1, toward_deg: 273.8, wavelength_m: null}
      - {height_m: 1.66, period_s: 12.8, toward_deg: 252.8, wavelength_m: null}
      current:
        speed_mps: 0.222
        toward_deg: 257.9
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.835, 0.7, 0.497, 0.204, 0.091, 0.073, 0.073, 0.073]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.571
      ingress_rate_m3ps: 0.000551
      ingress_limit_m3: 0.249
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1709.6, last_known_east_m: -506.6, last_known_depth_m: 445.0, depth_std_m: 11.0,
      time_since_contact_s: 576.0, cruise_speed_mps: 1.0278, heading_deg: 301.0, heading_std_deg: 30.7}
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
- id: val-028
  seed: 100036
  tags: [caribbean, mid, long_contact, rov]
  scenario:
    name: gen-100036
    description: 'Drawn by the scenario generator (generator) with seed 100036: caribbean, teos10 density,
      a dive to 311 m over 1487 m of water, 5.53 h since contact.'
    host_ship: {lat_deg: 17.811, lon_deg: -74.9115}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.2, from_deg: 68.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.43, period_s: 3.1, toward_deg: 248.3, wavelength_m: null}
      - {height_m: 0.54, period_s: 10.6, toward_deg: 257.4, wavelength_m: null}
      current:
        speed_mps: 0.36
        toward_deg: 281.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.774, 0.607, 0.391, 0.172, 0.131, 0.129, 0.129, 0.129]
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
      ingress_rate_m3ps: 0.00215
      ingress_limit_m3: 0.979
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1117.9, last_known_east_m: 142.7, last_known_depth_m: 311.0, depth_std_m: 13.0,
      time_since_contact_s: 19895.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 16.4}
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
- id: val-029
  seed: 100038
  tags: [ionian, deep, long_contact, sonar]
  scenario:
    name: gen-100038
    description: 'Drawn by the scenario generator (generator) with seed 100038: ionian, teos10 density,
      a dive to 133 m over 3600 m of water, 4.91 h since contact.'
    host_ship: {lat_deg: 36.5697, lon_deg: 18.0349}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 4.5, from_deg: 211.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.33, period_s: 2.7, toward_deg: 31.7, wavelength_m: null}
      - {height_m: 0.28, period_s: 7.7, toward_deg: 217.1, wavelength_m: null}
      current:
        speed_mps: 0.327
        toward_deg: 334.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.885, 0.788, 0.636, 0.391, 0.275, 0.249, 0.248, 0.248]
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
      ingress_rate_m3ps: 0.00245
      ingress_limit_m3: 0.622
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -441.6, last_known_east_m: 1063.1, last_known_depth_m: 133.0, depth_std_m: 28.0,
      time_since_contact_s: 17669.0, cruise_speed_mps: 1.0278, heading_deg: 2.3, heading_std_deg: 30.1}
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
- id: val-030
  seed: 100041
  tags: [caribbean, mid, slope, rov]
  scenario:
    name: gen-100041
    description: 'Drawn by the scenario generator (generator) with seed 100041: caribbean, teos10_xyz
      density, a dive to 341 m over 2438 m of water, 0.54 h since contact.'
    host_ship: {lat_deg: 21.7285, lon_deg: -84.3559}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.0, from_deg: 99.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.56, period_s: 7.7, toward_deg: 279.4, wavelength_m: null}
      - {height_m: 0.97, period_s: 9.5, toward_deg: 257.8, wavelength_m: null}
      current:
        speed_mps: 0.248
        toward_deg: 243.8
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.88, 0.777, 0.609, 0.315, 0.15, 0.1, 0.097, 0.097]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.63
      ingress_rate_m3ps: 0.00785
      ingress_limit_m3: 0.73
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -3054.8, last_known_east_m: -435.8, last_known_depth_m: 341.0, depth_std_m: 21.0,
      time_since_contact_s: 1937.0, cruise_speed_mps: 1.0278, heading_deg: 311.5, heading_std_deg: 26.3}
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
- id: val-031
  seed: 100043
  tags: [caribbean, deep, neutral, rov]
  scenario:
    name: gen-100043
    description: 'Drawn by the scenario generator (generator) with seed 100043: caribbean, teos10_xyz
      density, a dive to 98 m over 4766 m of water, 0.12 h since contact.'
    host_ship: {lat_deg: 19.042, lon_deg: -77.2555}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.8, from_deg: 59.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.9, period_s: 8.4, toward_deg: 239.6, wavelength_m: null}
      - {height_m: 0.84, period_s: 9.4, toward_deg: 278.7, wavelength_m: null}
      current:
        speed_mps: 0.799
        toward_deg: 275.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.912, 0.833, 0.699, 0.437, 0.25, 0.167, 0.156, 0.156]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.642
      ingress_rate_m3ps: 0.00139
      ingress_limit_m3: 0.087
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 380.8, last_known_east_m: -1023.1, last_known_depth_m: 98.0, depth_std_m: 20.0,
      time_since_contact_s: 439.0, cruise_speed_mps: 1.0278, heading_deg: 106.9, heading_std_deg: 43.4}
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
- id: val-032
  seed: 100044
  tags: [ionian, deep, long_contact, rov]
  scenario:
    name: gen-100044
    description: 'Drawn by the scenario generator (generator) with seed 100044: ionian, teos10_xyz density,
      a dive to 98 m over 3298 m of water, 5.15 h since contact.'
    host_ship: {lat_deg: 37.6374, lon_deg: 19.336}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 8.5, from_deg: 241.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.31, period_s: 5.5, toward_deg: 61.5, wavelength_m: null}
      - {height_m: 0.42, period_s: 8.8, toward_deg: 262.2, wavelength_m: null}
      current:
        speed_mps: 0.312
        toward_deg: 121.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.709, 0.512, 0.286, 0.111, 0.092, 0.092, 0.092, 0.092]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.53
      ingress_rate_m3ps: 0.0029
      ingress_limit_m3: 0.268
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -720.7, last_known_east_m: -3336.9, last_known_depth_m: 98.0, depth_std_m: 13.0,
      time_since_contact_s: 18543.0, cruise_speed_mps: 1.0278, heading_deg: 271.6, heading_std_deg: 15.4}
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
- id: val-033
  seed: 100045
  tags: [caribbean, shallow, slope, rov]
  scenario:
    name: gen-100045
    description: 'Drawn by the scenario generator (generator) with seed 100045: caribbean, teos10_xyz
      density, a dive to 96 m over 577 m of water, 0.22 h since contact.'
    host_ship: {lat_deg: 14.1571, lon_deg: -60.9569}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.2, from_deg: 64.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.22, period_s: 7.1, toward_deg: 244.3, wavelength_m: null}
      - {height_m: 1.47, period_s: 8.5, toward_deg: 281.6, wavelength_m: null}
      current:
        speed_mps: 0.402
        toward_deg: 288.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.781, 0.615, 0.39, 0.137, 0.079, 0.075, 0.075, 0.075]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.649
      ingress_rate_m3ps: 0.00387
      ingress_limit_m3: 0.79
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3324.6, last_known_east_m: 495.8, last_known_depth_m: 96.0, depth_std_m: 39.0,
      time_since_contact_s: 787.0, cruise_speed_mps: 1.0278, heading_deg: 142.2, heading_std_deg: 26.1}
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
- id: val-034
  seed: 100046
  tags: [caribbean, mid, sonar]
  scenario:
    name: gen-100046
    description: 'Drawn by the scenario generator (generator) with seed 100046: caribbean, teos10_xyz
      density, a dive to 120 m over 2983 m of water, 1.18 h since contact.'
    host_ship: {lat_deg: 9.9009, lon_deg: -76.8035}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.4, from_deg: 54.1, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.05, period_s: 5.0, toward_deg: 234.1, wavelength_m: null}
      - {height_m: 1.53, period_s: 9.1, toward_deg: 267.5, wavelength_m: null}
      current:
        speed_mps: 0.638
        toward_deg: 271.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.753, 0.576, 0.358, 0.159, 0.129, 0.127, 0.127, 0.127]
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
      ingress_rate_m3ps: 0.000554
      ingress_limit_m3: 0.851
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 233.5, last_known_east_m: 340.4, last_known_depth_m: 120.0, depth_std_m: 13.0,
      time_since_contact_s: 4235.0, cruise_speed_mps: 1.0278, heading_deg: 32.5, heading_std_deg: 35.5}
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
- id: val-035
  seed: 100049
  tags: [caribbean, mid, slope, auv]
  scenario:
    name: gen-100049
    description: 'Drawn by the scenario generator (generator) with seed 100049: caribbean, teos10_xyz
      density, a dive to 134 m over 1562 m of water, 0.36 h since contact.'
    host_ship: {lat_deg: 18.8421, lon_deg: -64.2616}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.6, from_deg: 69.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.98, period_s: 8.6, toward_deg: 249.9, wavelength_m: null}
      - {height_m: 2.22, period_s: 7.6, toward_deg: 264.8, wavelength_m: null}
      current:
        speed_mps: 0.367
        toward_deg: 299.6
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.912, 0.831, 0.692, 0.403, 0.175, 0.053, 0.033, 0.033]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.575
      ingress_rate_m3ps: 0.00796
      ingress_limit_m3: 0.688
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 3869.6, last_known_east_m: 2793.6, last_known_depth_m: 134.0, depth_std_m: 25.0,
      time_since_contact_s: 1304.0, cruise_speed_mps: 1.0278, heading_deg: 206.9, heading_std_deg: 34.4}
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
- id: val-036
  seed: 100050
  tags: [caribbean, mid, slope, neutral, sonar]
  scenario:
    name: gen-100050
    description: 'Drawn by the scenario generator (generator) with seed 100050: caribbean, teos10_xyz
      density, a dive to 834 m over 1277 m of water, 0.12 h since contact.'
    host_ship: {lat_deg: 11.9515, lon_deg: -68.5029}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 10.1, from_deg: 48.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.77, period_s: 6.3, toward_deg: 228.6, wavelength_m: null}
      - {height_m: 1.28, period_s: 7.2, toward_deg: 242.9, wavelength_m: null}
      current:
        speed_mps: 0.87
        toward_deg: 253.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.912, 0.833, 0.694, 0.407, 0.178, 0.055, 0.034, 0.034]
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
      ingress_rate_m3ps: 0.00104
      ingress_limit_m3: 0.196
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1180.3, last_known_east_m: 4786.8, last_known_depth_m: 834.0, depth_std_m: 24.0,
      time_since_contact_s: 447.0, cruise_speed_mps: 1.0278, heading_deg: 257.1, heading_std_deg: 40.5}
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
- id: val-037
  seed: 100051
  tags: [ionian, deep, neutral, sonar]
  scenario:
    name: gen-100051
    description: 'Drawn by the scenario generator (generator) with seed 100051: ionian, teos10 density,
      a dive to 862 m over 3105 m of water, 0.09 h since contact.'
    host_ship: {lat_deg: 36.2652, lon_deg: 19.8854}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.1, from_deg: 217.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.76, period_s: 6.0, toward_deg: 37.0, wavelength_m: null}
      - {height_m: 0.0, period_s: 5.5, toward_deg: 103.1, wavelength_m: null}
      current:
        speed_mps: 0.364
        toward_deg: 249.7
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.784, 0.628, 0.434, 0.253, 0.224, 0.223, 0.223, 0.223]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.514
      ingress_rate_m3ps: 0.00313
      ingress_limit_m3: 0.125
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -231.9, last_known_east_m: 1417.0, last_known_depth_m: 862.0, depth_std_m: 37.0,
      time_since_contact_s: 327.0, cruise_speed_mps: 1.0278, heading_deg: 285.8, heading_std_deg: 12.2}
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
- id: val-038
  seed: 100052
  tags: [caribbean, shallow, auv]
  scenario:
    name: gen-100052
    description: 'Drawn by the scenario generator (generator) with seed 100052: caribbean, teos10 density,
      a dive to 136 m over 478 m of water, 1.16 h since contact.'
    host_ship: {lat_deg: 11.2199, lon_deg: -65.5591}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.6, from_deg: 88.3, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.62, period_s: 5.7, toward_deg: 268.3, wavelength_m: null}
      - {height_m: 0.95, period_s: 8.9, toward_deg: 242.9, wavelength_m: null}
      current:
        speed_mps: 0.667
        toward_deg: 276.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.913, 0.835, 0.699, 0.424, 0.214, 0.109, 0.093, 0.093]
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
      ingress_rate_m3ps: 0.00104
      ingress_limit_m3: 0.425
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2170.0, last_known_east_m: 3714.4, last_known_depth_m: 136.0, depth_std_m: 17.0,
      time_since_contact_s: 4168.0, cruise_speed_mps: 1.0278, heading_deg: 217.8, heading_std_deg: 35.0}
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
- id: val-039
  seed: 100053
  tags: [ionian, mid, long_contact, rov]
  scenario:
    name: gen-100053
    description: 'Drawn by the scenario generator (generator) with seed 100053: ionian, paper density,
      a dive to 535 m over 2568 m of water, 3.99 h since contact.'
    host_ship: {lat_deg: 37.0248, lon_deg: 20.7587}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 3.7, from_deg: 348.7, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.21, period_s: 2.1, toward_deg: 168.7, wavelength_m: null}
      - {height_m: 0.4, period_s: 5.1, toward_deg: 259.0, wavelength_m: null}
      current:
        speed_mps: 0.144
        toward_deg: 74.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.846, 0.717, 0.522, 0.227, 0.103, 0.08, 0.08, 0.08]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.575
      ingress_rate_m3ps: 0.00344
      ingress_limit_m3: 0.871
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -2694.9, last_known_east_m: 1909.7, last_known_depth_m: 535.0, depth_std_m: 17.0,
      time_since_contact_s: 14360.0, cruise_speed_mps: 1.0278, heading_deg: 175.0, heading_std_deg: 11.7}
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
- id: val-040
  seed: 100063
  tags: [caribbean, deep, long_contact, sonar]
  scenario:
    name: gen-100063
    description: 'Drawn by the scenario generator (generator) with seed 100063: caribbean, teos10 density,
      a dive to 82 m over 5640 m of water, 5.66 h since contact.'
    host_ship: {lat_deg: 22.5664, lon_deg: -65.8443}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.2, from_deg: 71.0, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.69, period_s: 4.0, toward_deg: 251.0, wavelength_m: null}
      - {height_m: 1.08, period_s: 8.9, toward_deg: 239.8, wavelength_m: null}
      current:
        speed_mps: 0.963
        toward_deg: 304.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.802, 0.651, 0.45, 0.227, 0.177, 0.174, 0.174, 0.174]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.2
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.623
      ingress_rate_m3ps: 0.00862
      ingress_limit_m3: 0.98
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1830.5, last_known_east_m: -1935.5, last_known_depth_m: 82.0, depth_std_m: 24.0,
      time_since_contact_s: 20365.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 19.9}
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
- id: val-041
  seed: 100067
  tags: [caribbean, shallow, neutral, long_contact, auv]
  scenario:
    name: gen-100067
    description: 'Drawn by the scenario generator (generator) with seed 100067: caribbean, teos10 density,
      a dive to 446 m over 567 m of water, 3.68 h since contact.'
    host_ship: {lat_deg: 13.5297, lon_deg: -60.9167}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.7, from_deg: 89.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.97, period_s: 6.3, toward_deg: 269.5, wavelength_m: null}
      - {height_m: 1.95, period_s: 8.2, toward_deg: 237.6, wavelength_m: null}
      current:
        speed_mps: 0.457
        toward_deg: 303.3
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.905, 0.82, 0.676, 0.399, 0.208, 0.128, 0.119, 0.119]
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
      ingress_rate_m3ps: 0.0106
      ingress_limit_m3: 0.075
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 4347.5, last_known_east_m: 1039.7, last_known_depth_m: 446.0, depth_std_m: 15.0,
      time_since_contact_s: 13265.0, cruise_speed_mps: 1.0278, heading_deg: 32.3, heading_std_deg: 12.1}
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
- id: val-042
  seed: 100075
  tags: [ionian, shallow, rov]
  scenario:
    name: gen-100075
    description: 'Drawn by the scenario generator (generator) with seed 100075: ionian, teos10_xyz density,
      a dive to 62 m over 471 m of water, 0.42 h since contact.'
    host_ship: {lat_deg: 39.9449, lon_deg: 15.5365}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.5, from_deg: 102.6, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.39, period_s: 2.9, toward_deg: 282.6, wavelength_m: null}
      - {height_m: 1.07, period_s: 7.1, toward_deg: 293.8, wavelength_m: null}
      current:
        speed_mps: 0.126
        toward_deg: 171.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.855, 0.736, 0.559, 0.309, 0.217, 0.203, 0.202, 0.202]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.544
      ingress_rate_m3ps: 0.00415
      ingress_limit_m3: 0.513
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 734.9, last_known_east_m: 621.9, last_known_depth_m: 62.0, depth_std_m: 29.0,
      time_since_contact_s: 1501.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 34.1}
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
- id: val-043
  seed: 100077
  tags: [caribbean, mid, long_contact, auv]
  scenario:
    name: gen-100077
    description: 'Drawn by the scenario generator (generator) with seed 100077: caribbean, teos10_xyz
      density, a dive to 736 m over 1115 m of water, 2.51 h since contact.'
    host_ship: {lat_deg: 12.5189, lon_deg: -69.6229}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 12.5, from_deg: 68.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.63, period_s: 7.7, toward_deg: 248.5, wavelength_m: null}
      - {height_m: 2.09, period_s: 9.2, toward_deg: 233.2, wavelength_m: null}
      current:
        speed_mps: 0.333
        toward_deg: 299.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.796, 0.637, 0.415, 0.145, 0.072, 0.065, 0.065, 0.065]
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
      ingress_rate_m3ps: 0.00216
      ingress_limit_m3: 0.595
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -102.3, last_known_east_m: -1607.4, last_known_depth_m: 736.0, depth_std_m: 19.0,
      time_since_contact_s: 9034.0, cruise_speed_mps: 1.0278, heading_deg: 97.9, heading_std_deg: 38.3}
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
- id: val-044
  seed: 100078
  tags: [caribbean, mid, long_contact, rov]
  scenario:
    name: gen-100078
    description: 'Drawn by the scenario generator (generator) with seed 100078: caribbean, teos10_xyz
      density, a dive to 102 m over 1675 m of water, 3.29 h since contact.'
    host_ship: {lat_deg: 15.7912, lon_deg: -79.1454}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 7.7, from_deg: 98.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.96, period_s: 4.6, toward_deg: 278.5, wavelength_m: null}
      - {height_m: 0.67, period_s: 10.7, toward_deg: 269.9, wavelength_m: null}
      current:
        speed_mps: 0.699
        toward_deg: 292.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.924, 0.854, 0.732, 0.474, 0.26, 0.138, 0.114, 0.114]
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
      ingress_rate_m3ps: 0.00359
      ingress_limit_m3: 0.991
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 2022.6, last_known_east_m: 74.4, last_known_depth_m: 102.0, depth_std_m: 34.0,
      time_since_contact_s: 11859.0, cruise_speed_mps: 1.0278, heading_deg: 336.2, heading_std_deg: 23.2}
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
- id: val-045
  seed: 100079
  tags: [caribbean, mid, slope, neutral, long_contact, rov]
  scenario:
    name: gen-100079
    description: 'Drawn by the scenario generator (generator) with seed 100079: caribbean, teos10_xyz
      density, a dive to 819 m over 2343 m of water, 2.94 h since contact.'
    host_ship: {lat_deg: 9.796, lon_deg: -80.9824}
    sea:
      region: caribbean
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.4, from_deg: 105.9, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 2.59, period_s: 7.9, toward_deg: 285.9, wavelength_m: null}
      - {height_m: 1.39, period_s: 7.1, toward_deg: 239.1, wavelength_m: null}
      current:
        speed_mps: 1.0
        toward_deg: 279.2
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.767, 0.597, 0.382, 0.173, 0.137, 0.136, 0.136, 0.136]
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
      ingress_rate_m3ps: 0.00707
      ingress_limit_m3: 0.249
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1188.1, last_known_east_m: -501.7, last_known_depth_m: 819.0, depth_std_m: 35.0,
      time_since_contact_s: 10590.0, cruise_speed_mps: 1.0278, heading_deg: 171.9, heading_std_deg: 11.0}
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
- id: val-046
  seed: 100110
  tags: [ionian, mid, slope, sonar]
  scenario:
    name: gen-100110
    description: 'Drawn by the scenario generator (generator) with seed 100110: ionian, teos10 density,
      a dive to 100 m over 2441 m of water, 1.46 h since contact.'
    host_ship: {lat_deg: 38.3789, lon_deg: 17.7016}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 2.0, from_deg: 278.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.04, period_s: 0.9, toward_deg: 98.5, wavelength_m: null}
      - {height_m: 0.27, period_s: 8.0, toward_deg: 322.9, wavelength_m: null}
      current:
        speed_mps: 0.274
        toward_deg: 166.0
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.908, 0.825, 0.682, 0.395, 0.18, 0.077, 0.062, 0.062]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.501
      ingress_rate_m3ps: 0.00797
      ingress_limit_m3: 0.566
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: -1171.2, last_known_east_m: 4284.6, last_known_depth_m: 100.0, depth_std_m: 35.0,
      time_since_contact_s: 5263.0, cruise_speed_mps: 1.0278, heading_deg: null, heading_std_deg: 30.1}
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
- id: val-047
  seed: 100132
  tags: [ionian, mid, slope, sonar]
  scenario:
    name: gen-100132
    description: 'Drawn by the scenario generator (generator) with seed 100132: ionian, paper density,
      a dive to 203 m over 2590 m of water, 0.22 h since contact.'
    host_ship: {lat_deg: 37.6367, lon_deg: 20.4448}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: paper, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 5.6, from_deg: 238.2, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.21, period_s: 1.9, toward_deg: 58.2, wavelength_m: null}
      - {height_m: 0.05, period_s: 6.5, toward_deg: 280.5, wavelength_m: null}
      current:
        speed_mps: 0.296
        toward_deg: 55.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.853, 0.729, 0.537, 0.235, 0.097, 0.068, 0.067, 0.067]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.633
      ingress_rate_m3ps: 0.00138
      ingress_limit_m3: 0.244
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 1458.6, last_known_east_m: 580.7, last_known_depth_m: 203.0, depth_std_m: 11.0,
      time_since_contact_s: 777.0, cruise_speed_mps: 1.0278, heading_deg: 131.8, heading_std_deg: 26.6}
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
- id: val-048
  seed: 100135
  tags: [ionian, mid, slope, rov]
  scenario:
    name: gen-100135
    description: 'Drawn by the scenario generator (generator) with seed 100135: ionian, teos10 density,
      a dive to 103 m over 2330 m of water, 0.16 h since contact.'
    host_ship: {lat_deg: 38.5797, lon_deg: 20.2797}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 6.1, from_deg: 231.4, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 0.62, period_s: 3.7, toward_deg: 51.4, wavelength_m: null}
      - {height_m: 0.95, period_s: 8.7, toward_deg: 281.2, wavelength_m: null}
      current:
        speed_mps: 0.202
        toward_deg: 331.1
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.877, 0.772, 0.606, 0.333, 0.196, 0.163, 0.161, 0.161]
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
      ingress_rate_m3ps: 0.000794
      ingress_limit_m3: 0.237
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 549.3, last_known_east_m: -322.8, last_known_depth_m: 103.0, depth_std_m: 12.0,
      time_since_contact_s: 583.0, cruise_speed_mps: 1.0278, heading_deg: 214.6, heading_std_deg: 22.5}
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
- id: val-049
  seed: 100160
  tags: [ionian, mid, slope, auv]
  scenario:
    name: gen-100160
    description: 'Drawn by the scenario generator (generator) with seed 100160: ionian, teos10_xyz density,
      a dive to 188 m over 2433 m of water, 0.13 h since contact.'
    host_ship: {lat_deg: 38.5647, lon_deg: 19.2943}
    sea:
      region: ionian
      bathymetry_file: null
      density: {mode: teos10_xyz, paper_max_depth_m: 1640.0}
      wind: {speed_10m_mps: 11.3, from_deg: 321.5, reference_depth_m: 50.0, current_factor: 0.02}
      waves:
      - {height_m: 1.67, period_s: 5.9, toward_deg: 141.5, wavelength_m: null}
      - {height_m: 1.08, period_s: 6.4, toward_deg: 254.8, wavelength_m: null}
      current:
        speed_mps: 0.15
        toward_deg: 115.5
        profile_depth_m: [0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0]
        profile_factor: [1.0, 0.897, 0.805, 0.652, 0.359, 0.162, 0.083, 0.075, 0.074]
        bottom_layer_m: 20.0
      seafloor_friction: 0.1
      drag_correction_alpha: 1.0
      forcing_correction_beta: 1.0
    submersible:
      mass_kg: 17000.0
      length_m: 7.1
      width_m: 2.6
      height_m: 3.7
      displacement_m3: 16.575
      ingress_rate_m3ps: 0.0189
      ingress_limit_m3: 0.965
      ingress_density_kgpm3: 1028.0
      dynamics: physical
      drag_coefficient: 1.0
      added_mass_coefficient: [0.5, 0.5, 0.9]
      linear_drag_kgps: [2000.0, 2000.0, 5000.0]
    loss: {last_known_north_m: 145.3, last_known_east_m: -3323.7, last_known_depth_m: 188.0, depth_std_m: 20.0,
      time_since_contact_s: 469.0, cruise_speed_mps: 1.0278, heading_deg: 51.1, heading_std_deg: 39.9}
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
