# Head-neck skeleton (thesis A.1, A.2; Lee & Terzopoulos 2006 "Heads Up!").
# Frame: x forward, y left, z up (REP-103), metres, kilograms, seconds, radians unless named _deg.
# Each movable link is a body whose frame sits at the centre of its joint with the link below
# (intervertebral disc centre, or the occipital condyles for the skull). Bodies are listed from the
# base upward; each joint has three hinges in the order axial_rotation (z), flexion (y),
# lateral_bending (x), so the skull's orientation composes as intrinsic z-y-x (yaw, pitch, roll).
physics:
  timestep: 0.00025          # 4 kHz, the reflex loop rate
  integrator: implicitfast
  gravity: [0.0, 0.0, -9.81]

base:                         # immobile thorax / shoulder girdle (T1 and below), welded to the world
  name: base
  pos: [0.0, 0.0, 0.0]

links:
  # height: distance from this joint centre to the next joint centre above (along z at rest)
  # mass includes the segment's share of neck soft tissue; inertia is the diagonal at the COM
  - {name: C7, height: 0.017, mass: 0.25, com: [-0.005, 0.0, 0.008], inertia: [3.0e-4, 2.4e-4, 4.4e-4]}
  - {name: C6, height: 0.016, mass: 0.22, com: [-0.005, 0.0, 0.008], inertia: [2.6e-4, 2.1e-4, 3.9e-4]}
  - {name: C5, height: 0.016, mass: 0.22, com: [-0.005, 0.0, 0.008], inertia: [2.6e-4, 2.1e-4, 3.9e-4]}
  - {name: C4, height: 0.016, mass: 0.22, com: [-0.005, 0.0, 0.008], inertia: [2.6e-4, 2.1e-4, 3.9e-4]}
  - {name: C3, height: 0.016, mass: 0.22, com: [-0.005, 0.0, 0.008], inertia: [2.6e-4, 2.1e-4, 3.9e-4]}
  - {name: C2, height: 0.022, mass: 0.24, com: [-0.004, 0.0, 0.011], inertia: [2.8e-4, 2.3e-4, 4.0e-4]}
  - {name: C1, height: 0.012, mass: 0.18, com: [-0.004, 0.0, 0.006], inertia: [2.4e-4, 1.8e-4, 3.8e-4]}
  - {name: skull, height: 0.0, mass: 4.5, com: [0.012, 0.0, 0.035], inertia: [0.022, 0.024, 0.016]}

joints:
  axes:                        # hinge name suffix -> axis in the parent-aligned body frame
    axial_rotation: [0, 0, 1]
    flexion: [0, 1, 0]         # positive = nose down (flexion), negative = extension
    lateral_bending: [1, 0, 0] # positive = right ear down (roll right), negative = left
  armature: 0.0005             # added rotational inertia of the disc and surrounding tissue, kg m^2
  # A.2: tau = -k_s (q - q_0) - k_d qdot, per link and hinge (N m / rad, N m s / rad)
  stiffness:
    default: {axial_rotation: 1.5, flexion: 4.0, lateral_bending: 4.0}
    C1: {axial_rotation: 0.3, flexion: 4.0, lateral_bending: 4.0}     # the loose atlanto-axial joint
  damping:
    default: {axial_rotation: 0.05, flexion: 0.05, lateral_bending: 0.05}
  # natural resting angles q_0 (degrees): a mild cervical lordosis that leaves the head level
  rest_angles_deg:
    C7: {flexion: 3.0}
    C6: {flexion: 2.0}
    C5: {flexion: 1.0}
    C4: {flexion: 0.0}
    C3: {flexion: -1.0}
    C2: {flexion: -2.0}
    C1: {flexion: -1.0}
    skull: {flexion: -2.0}

# Where the neck sits in the face's `head` frame (x the subject's left, y up, z towards the viewer, cm, as
# the face mesh): the skull joint (occipital condyles) at the all-zero posture, about 2 cm below and 1.5 cm
# behind the jaw's pivot (config/face/tissue.yaml). Only for drawing the vertebrae beside the face
# (the simulator's /neck/markers); the renderer turns the face about the head frame's origin.
head_frame:
  skull_joint_cm: [0.0, -1.7, -5.0]

# How a head rotation is shared among the joints (fractions per axis, each column sums to 1).
# Roughly half of axial rotation happens at C1-C2 (the C1 joint here: C1 over C2), flexion is
# spread over all levels with a larger share at the occipital joint, lateral bending is carried by
# C2-C7 (White & Panjabi ranges of motion).
rotation_share:
  #        axial  flexion  lateral
  C7:     [0.05,  0.10,    0.13]
  C6:     [0.06,  0.12,    0.15]
  C5:     [0.07,  0.13,    0.16]
  C4:     [0.07,  0.13,    0.16]
  C3:     [0.07,  0.12,    0.15]
  C2:     [0.06,  0.10,    0.13]
  C1:     [0.50,  0.10,    0.04]
  skull:  [0.12,  0.20,    0.08]

# Named attachment landmarks, in each body's frame (left side: y >= 0; right side mirrored).
landmarks:
  base:
    manubrium: [0.075, 0.012, -0.070]
    clavicle_medial: [0.065, 0.040, -0.060]
    clavicle_lateral: [0.020, 0.110, -0.030]
    acromion: [-0.010, 0.160, -0.030]
    scapula_superior_angle: [-0.075, 0.085, -0.070]
    rib1: [0.035, 0.045, -0.030]
    rib2: [0.015, 0.065, -0.050]
    T1_spinous: [-0.060, 0.0, -0.010]
    T3_spinous: [-0.070, 0.0, -0.050]
    T2_transverse: [-0.030, 0.030, -0.030]
    T4_transverse: [-0.035, 0.032, -0.070]
    T1_body: [0.010, 0.0, -0.010]
    T3_body: [0.012, 0.0, -0.045]
    upper_back_ligament: [-0.065, 0.0, -0.030]
  vertebra:                     # shared by C2..C7 (C1 and the skull have their own)
    body_anterior: [0.013, 0.0, 0.008]
    body_anterolateral: [0.010, 0.010, 0.008]
    transverse_anterior: [0.006, 0.026, 0.008]
    transverse_posterior: [-0.004, 0.028, 0.008]
    articular: [-0.014, 0.019, 0.008]
    lamina: [-0.026, 0.008, 0.006]
    spinous: [-0.045, 0.004, 0.002]
  C1:
    anterior_tubercle: [0.018, 0.004, 0.006]
    transverse: [-0.002, 0.038, 0.006]
    posterior_tubercle: [-0.032, 0.004, 0.006]
  C2:
    spinous: [-0.045, 0.004, 0.006]
  skull:
    basiocciput: [0.018, 0.010, 0.006]
    jugular_process: [0.002, 0.034, 0.004]
    mastoid: [-0.006, 0.048, 0.006]
    inferior_nuchal_medial: [-0.040, 0.012, 0.012]
    inferior_nuchal_lateral: [-0.034, 0.034, 0.010]
    superior_nuchal_medial: [-0.062, 0.018, 0.032]
    superior_nuchal_lateral: [-0.052, 0.044, 0.024]
    occipital_protuberance: [-0.068, 0.004, 0.036]
