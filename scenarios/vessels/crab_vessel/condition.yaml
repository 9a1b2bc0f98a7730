# Crab vessel loading condition, written by tools/make_crab_vessel.py.
# Keys: hydro/loading_condition_reader.hpp; lengths in m from the AP / keel.
draught_m: 3.8
trim_m: 0.0
mass_kg: 1700000.0
lcg_m: 25.88             # at the LCB: even keel
kg_m: 4.37               # KM 5.217 m - GM 0.85 m
roll_radius_of_gyration_m: 4.48   # 0.40 B
pitch_radius_of_gyration_m: 15.0  # 0.25 x 60 m (length in the water)
yaw_radius_of_gyration_m: 15.0
water_density_kg_m3: 1025.0
gravity_m_s2: 9.81
