# The scenario generator's ranges (subsearch_env.envs.generator_config.GeneratorConfig).
#   subsearch scenario --generator configs/generator.yaml --seed 17 --out s17.yaml [--fleet]
# Every {low, high} is drawn uniformly, or log-uniformly where marked (quantities spread over
# decades). Unknown keys and out-of-range values are errors naming the field. Directions are
# degrees clockwise from north; a direction range may run past 360 ({low: 300, high: 420} is
# north-west through north to east-north-east). docs/generator.md explains each choice.
# The frozen suites (configs/suites/) hold their scenarios whole: editing this file changes the
# train suite (the generator itself), never val or test.
name: generator

loss:
  # Tourist and research submersibles dive from tens of metres to about a kilometre (the
  # shipped scenarios: 150 and 200 m). Log-uniform: as many dives to 50-220 m as to 220-1000 m.
  dive_depth_m: {low: 50.0, high: 1000.0}            # log-uniform
  depth_std_m: {low: 10.0, high: 40.0}               # how well the last depth is known
  # Where contact was lost, from the host ship: within the few-km range of a USBL acoustic
  # tracking system (the shipped scenarios: 2.5 km).
  offset_m: {low: 0.0, high: 5000.0}
  # Last contact to the start of the search: 5 min (a missed check-in is noticed at once) to
  # 6 h (the loss is noticed only when the dive is overdue; Titan, 2023, lost contact 1 h 45 min
  # into its dive and was reported overdue hours later). The vehicle may have cruised on for
  # all of it: 6 h at 3.7 km/h is 22 km. Log-uniform: short and long delays equally often.
  time_since_contact_s: {low: 300.0, high: 21600.0}  # log-uniform
  heading_std_deg: {low: 10.0, high: 45.0}           # the planned track, known roughly
  unknown_heading_probability: 0.1                   # no track at all: heading uniform

submersible:
  # The dry hull's mean density minus the surface water's at the ship: trimmed near neutral
  # for the site, to the ~50 kg ballast steps of a 17-t vehicle (3 kg/m^3 on 16.5 m^3).
  trim_kgpm3: {low: -3.0, high: 3.0}
  # Flooding: a leaking penetrator (tens of litres) to a flooded compartment (the default
  # 0.3 m^3; 1 m^3 at most). At the default hull, 0.3 m^3 makes it 19 kg/m^3 denser than
  # surface water: neutral at ~4.3 km in the Caribbean, on the seafloor above that. Smaller
  # floods hang in mid-water over deep basins.
  ingress_limit_m3: {low: 0.05, high: 1.0}
  # 0.5 L/s (a weeping seal) to 20 L/s (a 2-cm^2 breach at 150 m lets in ~10 L/s).
  ingress_rate_m3ps: {low: 0.0005, high: 0.02}       # log-uniform
  min_sinking_excess_kgpm3: 2.0   # lighter floods are redrawn: a hull that floats back up
                                  # is no seafloor search

devices: [rov, auv, sonar]        # the paper's three selected devices (§7.3)
fleet_size: {low: 1, high: 3}     # distinct devices of a fleet instance
fleet_targets: {low: 1, high: 3}  # submersibles lost together (a fleet instance)

seafloor_clearance_m: 100.0       # water under the dive, at the ship and the last position
edge_margin_m: 20000.0            # the cruise reach stays this far inside the grid: the drift
                                  # (km of current drift) and the belief grid fit on it
max_tries: 2000                   # host-ship draws before a sea is declared to have no room
drift_probability: 0.0            # share of targets that keep drifting while searched (test-moving: 1)

seas:
  # The paper's sea (shipped ETOPO5 36..41N 15..22E, Levitus T/S): an enclosed basin, 3-4 km
  # deep in the middle, steep Calabrian and Hellenic slopes.
  - region: ionian
    base: ionian                  # hull, uncertainty model, integration, friction
    weight: 1.0
    # eq 1 is a fit to Ionian water, so the paper mode is honest here (to 1,640 m).
    density_modes: [teos10, teos10_xyz, paper]
    wind:
      # Mediterranean winds blow from every quarter (maestrale NW, bora NE, scirocco SE);
      # annual means 5-7 m/s (shipped navy winds). 14 m/s (Beaufort 6-7) is about where ROV
      # launch and recovery stop.
      speed_10m_mps: {low: 1.0, high: 14.0}
      from_deg: {low: 0.0, high: 360.0}
    waves:
      # Short fetches of an enclosed sea: seas rarely fully developed; swell low and short.
      development: {low: 0.3, high: 0.9}
      swell_height_m: {low: 0.0, high: 1.5}
      swell_period_s: {low: 5.0, high: 9.0}
      swell_toward_deg: {low: 0.0, high: 360.0}
    current:
      # The Ionian's surface circulation (the Atlantic-Ionian Stream, the Calabrian coastal
      # current, mesoscale eddies): 0.05-0.4 m/s, any direction (the default: 0.25 m/s).
      speed_mps: {low: 0.05, high: 0.4}
      toward_deg: {low: 0.0, high: 360.0}
      # The Atlantic-water layer is 100-300 m thick; deep flows are a few cm/s.
      decay_depth_m: {low: 100.0, high: 500.0}       # log-uniform
      deep_factor: {low: 0.05, high: 0.25}

  # The Caribbean extension (shipped ETOPO5 9..23N 88..59W): the Colombian and Venezuelan
  # basins, 4-5 km deep, the Cayman Trough past 7 km; trade winds and the Caribbean Current.
  - region: caribbean
    base: caribbean
    weight: 1.0
    # eq 1 is an Ionian fit, not this sea's water: TEOS-10 only.
    density_modes: [teos10, teos10_xyz]
    wind:
      # Trade winds: 4-13 m/s from east-north-east to east-south-east (shipped navy winds:
      # 8.0 m/s from 76 deg at 15N 75W).
      speed_10m_mps: {low: 4.0, high: 13.0}
      from_deg: {low: 45.0, high: 110.0}
    waves:
      # Long ocean fetch under steady trades; Atlantic swell running west-south-west.
      development: {low: 0.5, high: 1.0}
      swell_height_m: {low: 0.5, high: 2.5}
      swell_period_s: {low: 7.0, high: 13.0}
      swell_toward_deg: {low: 220.0, high: 300.0}
    current:
      # The Caribbean Current: 0.2-1 m/s westward at the surface, meandering (the default:
      # 0.6 m/s toward 280).
      speed_mps: {low: 0.2, high: 1.0}
      toward_deg: {low: 240.0, high: 310.0}
      decay_depth_m: {low: 150.0, high: 800.0}       # log-uniform
      deep_factor: {low: 0.03, high: 0.2}
