# The clay soil of the paper (docs/source-study.md, rotary-tilled clay, Liuyang) and the steel of its devices: every
# paper scene reads its materials and interactions from here (`materials_file: materials/paper_clay.yaml`,
# docs/scene-format.md), so a calibration changes one file.
#
# Where each value comes from:
# - soil and steel: the paper's Table 4 (density, shear modulus, Poisson's ratio).
# - [soil, soil] restitution 0.45, [soil, steel] restitution 0.40 and rolling friction 0.15: the paper's Table 3
#   (from the literature it cites), not calibrated.
# - [soil, soil] friction_static 0.32, friction_rolling 0.10, surface_energy_J_m2 5.5 and [soil, steel]
#   friction_static 0.51: the paper's own calibration (section 3.3, EDEM, stacking angle 39.0 deg). rollsim's
#   calibration of these four (scenes/calibration/stacking_angle_jkr.cal.yaml, docs/calibration-results.md)
#   has not finished; until it does these are the paper's values, not rollsim's.
# - bond: the paper's calibration (section 3.4, firmness 201.6 kPa at 30 mm); with them no bond can break
#   (docs/penetration.md), and rollsim's firmness calibration will replace them.
# A scene whose contact law has no JKR or no bond part leaves those values out and names them in its log.
name: paper_clay
description: the paper's clay soil and steel; friction, JKR and bonds at the paper's calibrated values

materials:
  soil:  {density_kg_m3: 2680, shear_modulus_Pa: 1.2e6, poisson_ratio: 0.38}
  steel: {density_kg_m3: 7850, shear_modulus_Pa: 7.0e10, poisson_ratio: 0.3}

interactions:   # [soil, soil] first and [soil, steel] second: the calibration files address them as 0 and 1
  - pair: [soil, soil]
    restitution: 0.45
    friction_static: 0.32
    friction_rolling: 0.10
    surface_energy_J_m2: 5.5
    bond: {normal_stiffness_N_m3: 2.1e6, shear_stiffness_N_m3: 2.2e6, normal_strength_Pa: 0.55e6,
           shear_strength_Pa: 0.55e6, disc_radius_m: 0.012,
           yield: {break_plastic_displacement_m: 0}}   # 0: brittle, EDEM's bond (a ductile one: > 0, docs/contact-models.md)
  - {pair: [soil, steel], restitution: 0.40, friction_static: 0.51, friction_rolling: 0.15}
