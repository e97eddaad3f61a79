# The head around the face mask, the neck and the top of the torso, as the renderer draws them
# (cm, head frame at rest: x subject's left, y up, z forward; colours RGB 0-255).
enabled: true                # false: the face mask alone, as before issue 18 (on since session 11: docs/face.md)
camera:                      # overrides render.yaml's camera when the head is drawn: head and shoulders
  distance_cm: 61.0
  target: [0.0, -2.0, 0.0]
# The head turns about the neck: where the neck sits in this frame is config/neck/model.yaml's
# head_frame.skull_joint_cm (the same that places the simulator's RViz markers).

shell:                       # cranium, back of the head and underside of the jaw, joined to the face's outer boundary
  centre: [0.0, 3.5, -3.5]   # the shell's rings run from the face boundary along great circles about this point ...
  back_pole: [0.0, 0.1, -1.0]  # ... and close in this direction (the back of the head)
  rings: 26
  fine_rings: 3              # rings at the face boundary's full resolution; beyond, every other column
  blend: 0.2                # fraction of each path over which the face's edge (position and slope) blends into the cranium
  smoothing_passes: 8        # the face boundary zigzags: the shell's rings are smoothed along the loop away from it
  follow: 0.18               # fraction of each path that follows the face boundary's motion (the jaw, the brows)
  cranium_semi_axes:         # an ellipsoid about `centre`, one semi-axis per half-axis
    lateral: 7.9
    up: 10.6
    down: 8.6
    front: 9.0
    back: 10.0
  occiput: {direction: [0.0, 0.15, -1.0], bulge_cm: 0.6, width: 0.5}   # the back of the skull rounds out
  jaw_floor:                 # underneath, a plane through the chin rising toward the back (the neck covers most of it)
    point: [0.0, -9.6, 4.3]
    slope: 0.45              # cm up per cm back
    softness_cm: 1.2

hair:
  colour: [58, 42, 32]
  noise: 0.16                # relative brightness variation ...
  noise_wavelength_cm: 2.0   # ... over about this distance
  thickness_cm: 0.8          # the cap stands this far off the scalp (tapering to 0 at the hairline)
  softness_cm: 1.2           # width of the colour transition at the hairline
  # hairline height (y, cm) against the azimuth about the vertical axis through the shell centre
  # (0 = front, 90 = over the ear, 180 = back of the head); interpolated, symmetric
  hairline_azimuth_deg: [0, 25, 45, 62, 75, 92, 108, 125, 150, 180]
  hairline_height_cm: [9.4, 9.0, 7.6, 5.0, 4.0, 4.6, 2.0, -2.5, -5.0, -6.0]

ears:                        # left ear (the right one mirrored)
  centre: [7.4, 1.0, -4.2]
  height_cm: 6.6
  width_cm: 3.4
  thickness_cm: 0.6
  tilt_deg: 14               # top leans back
  flare_deg: 30              # the back edge stands off the head
  rim_height_cm: 0.3         # the helix
  bowl_depth_cm: 0.45        # the concha
  colour: [200, 148, 128]

interior:                    # a dark inside of the head, seen through the eye and mouth openings
  scale: 0.78                # x the cranium shape about the shell centre (the face's skull layer is at >= 0.82)
  colour: [70, 35, 35]

neck:
  rings: 11
  segments: 32
  bottom_cm: -4.0            # rings from this far below the neck model's base (inside the torso) ...
  top_cm: 3.0                # ... to this far above the skull joint (inside the head)
  # cross-section against the height above the base (cm): half-width, front and back extents from
  # the spine (the vertebral bodies' line of the neck model)
  profile_height_cm: [-4.0, -2.8, 1.2, 5.2, 8.7, 11.0, 14.5]
  half_width_cm:     [7.2, 6.6, 5.7, 5.4, 5.7, 6.1, 3.0]
  front_cm:          [6.8, 6.4, 6.0, 5.8, 5.6, 5.4, 3.0]
  back_cm:           [6.6, 6.0, 5.2, 5.0, 5.8, 6.8, 3.0]   # the top tapers inside the head
  skin_blend_cm: 1.6         # skinning: each vertebra's weight fades linearly over this distance beyond its segment

torso:                       # a shirt over the shoulders and chest; fixed to the neck model's base
  colour: [72, 86, 108]
  segments: 56
  # cross-sections (superellipses about the base, z forward of it) from the collar down; the collar
  # dips at the front by `neckline_dip_cm`
  height_cm:      [0.4, -0.8, -2.8, -5.0, -7.3, -10.8, -15.8, -24.8]
  half_width_cm:  [6.9, 9.0, 12.5, 16.5, 19.4, 20.8, 20.6, 19.5]
  front_cm:       [7.2, 7.8, 9.0, 9.8, 10.4, 10.8, 11.0, 11.0]
  back_cm:        [6.6, 7.2, 8.0, 8.6, 9.0, 9.4, 9.8, 10.0]
  exponent:       [2.0, 2.2, 2.6, 3.0, 3.2, 3.2, 3.2, 3.2]   # 2 = ellipse, larger = squarer
  centre_z_cm: 0.6
  neckline_dip_cm: 3.0
  collar_thickness_cm: 0.5

lighting:                    # the room, beyond render.yaml's key and fill lights (baked per vertex like them)
  neck_shadow:               # the head's shadow on the neck and chest from the key light: the head as an
    centre: [0.0, 0.5, 0.0]  # ellipsoid (head frame) that turns with the head
    semi_axes: [7.5, 10.0, 9.5]
    softness_cm: 2.5
    strength: 0.55
  under_jaw_ambient: 0.7     # ambient light left under the jaw, fading back to 1 over `under_jaw_cm`
  under_jaw_cm: 5.0

backdrop:                    # a plain wall behind the subject, brighter at the top
  distance_cm: 45.0          # behind the head frame's origin
  top: [170, 172, 168]
  bottom: [128, 130, 128]
