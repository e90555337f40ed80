# The Cognitive Program for `unicorn` (paper, Figure 5b: Robot Unicorn Attack).
# Format: README.md in this folder. Frame pixels of the square 512x512 window.
task: unicorn
game: unicorn
description: >
  Find the unicorn, trace the platforms' tops. On the ground: dash into a star
  ahead on the same platform; press jump near the platform's edge (or before a
  wall) and hold it; hop at a fairy above when the platform goes on. In the
  air: dash into a star in the way; hold while the next platform is not in
  sight (the float); release when the learned jump model says releasing lands
  on it; press again in the air when even the float falls short. Dolphins and
  sparkles are ignored (class other).

parameters:
  speed_frames:    {type: int, bind: params.speed_frames, default: 15}
  # The scroll is the interquartile mean of the window's shifts, not their
  # median: traced ends sit on the tracer's 8 px grid, so the shifts take a
  # few values (27 px/s apart) that the median snaps to. perceive, seed 5000,
  # 1200 frames: |error| median 20.0 -> 12.1 px/s, within +-20 48% -> 63%.
  speed_middle_share: {type: number, default: 0.5}
  # Measured and not adopted (session 19): the median of the last 45 shifts
  # (speed_frames 45, speed_middle_share 0), carried to the present frame
  # along its trend floored at 2 px/s^2 (speed_trend_max_px_s2 3,
  # speed_trend_min_px_s2 2: the game's speed keeps rising through the
  # seconds of a flight with no platform end in view), the wish's start speed
  # until the first shift (start_speed_px_s 420), no shift under 390 px/s
  # (min_speed_px_s: the pale background rocks scroll at about 0.65 of the
  # world and were taken for it while the window was young), and none while
  # the camera's pull over its frames is over 0.3 of the running speed
  # (max_pull_share). It reads the speed better: perceive --player agent, the
  # 100 frames before each jump press, within +-20 px/s 70.0% -> 91.7%,
  # within +-50 81.3% -> 92.3%, |error| median 8.0 -> 4.6 px/s. But the
  # program plays worse with it: eval (virtual), seeds 1-45, mean per game
  # 113,935 -> 69,978, higher in 12 of the 45 games; at fixed 16 ms, seeds
  # 1-20, 85,635 -> 79,609 (median 91,653 -> 60,516). The strategy below was
  # tuned with the speed this window reads.
  # Also measured and not adopted (session 20): this window with the start
  # speed (420), the 390 floor, the pull share (0.3) and the trend (max 3,
  # floor 2) on. Before-jump frames within +-20 px/s 70.0% -> 88.4%, within
  # +-50 81.3% -> 94.5%, |error| median 8.0 -> 5.9 px/s; eval (virtual),
  # stopped after 61 games (seeds 1-61): mean per game 109,493 -> 85,813,
  # median 89,264 -> 76,590, higher in 31 of the 61; a run's median life
  # 84.6 -> 82.7 s, wall deaths 35 -> 44.
  speed_trend_max_px_s2: {type: number, default: 0}
  speed_trend_min_px_s2: {type: number, default: 2}
  start_speed_px_s: {type: number, default: 0, doc: a wish starts at this scroll speed (0 - no speed until a shift)}
  min_speed_px_s:  {type: number, default: 270, doc: no platform scrolls slower}
  max_pull_share:  {type: number, default: 0}
  unicorn_class:   {type: int, default: 0}
  star_class:      {type: int, default: 1}
  fairy_class:     {type: int, default: 2}
  # Game facts (the body and the float; the jump itself is the learned model).
  body_h_px:       {type: number, default: 30, doc: the unicorn's height at the closest zoom}
  float_fall_px_s: {type: number, default: 70, doc: fall speed of a held float (star-rt train jumps --game unicorn prints it)}
  hold_max_s:      {type: number, default: 1.6, doc: the float ends after so long a press}
  dash_cooldown_s: {type: number, default: 1.0}
  dash_s:          {type: number, default: 0.35, doc: a dash holds the altitude this long}
  # The unicorn, tracked (curve_external_functions; perceive's unicorn_tracked).
  # Its detections have 45-50 votes at 0.98 confidence; the false ones a median
  # of 31 at 0.62. Hidden by a blast (after a dash into a star), its x is
  # carried: on at the dash's push while the dash lasts, back home at the
  # camera's rate (the camera springs back to keep it at its anchor, so it also
  # scrolls k times the unicorn's offset from home faster than the unicorn
  # runs: the scroll's spike in a dash). perceive, seeds 5000-5001, 2000
  # frames: tracked unicorn 89.1% -> 96.3% of visible frames, 3% -> 20% of the
  # 345 hidden ones; scene speed within +-20 px/s 60% -> 63%, p95 296 -> 189.
  player_min_strength: {type: number, default: 40, doc: weaker unicorn detections (votes x confidence) are other things}
  takeover_frames: {type: int, default: 10, doc: unseen this long a strong detection elsewhere is the unicorn}
  camera_return_per_s: {type: number, default: 4, doc: the camera pulls the unicorn back to its home x at this rate (1/s)}
  camera_pull_min_px: {type: number, default: 15, doc: offsets from home beyond the predicted one up to this are detection jitter (no pull)}
  # The scroll in the agent's own dashes: the camera's pull is predicted from
  # its dash presses (an efference copy: the push, then the spring back), not
  # read off the unicorn's detected centre, which moves 5-15 px between poses
  # (20-60 px/s of pull). Shifts far from the running speed plus the predicted
  # pull (a slower layer, ends paired wrongly) are not counted, and a lost
  # wish starts the speed afresh; a predicted push the unicorn does not show
  # (a key that went nowhere) is dropped. perceive --player agent, seeds
  # 5000-5001, 2000 frames, the 100 frames before each jump press: within
  # +-20 px/s 19% -> 81%, within +-50 43% -> 91%, |error| median 55 -> 7 px/s.
  dash_push_px_s:  {type: number, default: 520, doc: a dash carries the unicorn this much faster than the world at the closest zoom}
  speed_gate:      {type: number, default: 0.25, doc: a scroll shift counts only this close to the predicted one (a share of the running speed) ...}
  gate_stale_s:    {type: number, default: 1.0, doc: ... unless none has counted for this long}
  forget_speed_frames: {type: int, default: 90, doc: the unicorn unseen this long (a lost wish) - its speed is measured afresh}
  # Strategy.
  edge_lead_s:     {type: number, default: 0.09, doc: press this long before the edge (plus the key latency)}
  star_within_px:  {type: number, default: 150, doc: dash when a star is this close ahead}
  star_dy_px:      {type: number, default: 45, doc: a star this close in height is in the way}
  fairy_within_px: {type: number, default: 120}
  fairy_rise_px:   {type: number, default: 130, doc: fairies up to this far above are worth a hop}
  min_run_px:      {type: number, default: 50, doc: a landing must leave this much platform ahead}
  clearance_px:    {type: number, default: 4}
  object_band_px:  {type: number, default: 140, doc: objects are primed this far above the traced tops}

start:
  - set_gaze: {fx: 0.5, fy: 0.5}
  - prime_region: {x0: 0, x1: 0.45, floor: 0.3}

frame:
  - load_new_frame
  - feed_forward_pass
  - curve_external_functions:
      player_class: $unicorn_class
      speed_frames: $speed_frames
      speed_middle_share: $speed_middle_share
      body_h_px: $body_h_px
      float_fall_px_s: $float_fall_px_s
      hold_max_s: $hold_max_s
      dash_s: $dash_s
      player_min_strength: $player_min_strength
      takeover_frames: $takeover_frames
      camera_return_per_s: $camera_return_per_s
      camera_pull_min_px: $camera_pull_min_px
      dash_push_px_s: $dash_push_px_s
      speed_gate: $speed_gate
      gate_stale_s: $gate_stale_s
      forget_after_frames: $forget_speed_frames
      speed_trend_max_px_s2: $speed_trend_max_px_s2
      speed_trend_min_px_s2: $speed_trend_min_px_s2
      start_speed_px_s: $start_speed_px_s
      min_speed_px_s: $min_speed_px_s
      max_pull_share: $max_pull_share
  - call: play
  - update_fixation_history
  # Priming for the next frame: the unicorn's part of the window, and a band
  # above the platforms' tops, where stars stand and fairies float.
  - prime_region: {x0: 0, x1: 0.45, floor: 0.3}
  - prime_above_platforms: {band_px: $object_band_px}

methods:
  play:
    doc: unicorn found?
    if: player_found
    then: {call: star}
    else:
      do:   # hidden (an explosion) or lost: look where it runs
        - set_gaze: {fx: 0.25, fy: 0.6}

  star:
    doc: a star in the way, and the dash ready?
    if: {target_ahead: {class: $star_class, within_px: $star_within_px, above_px: $star_dy_px, below_px: $star_dy_px}}
    then: {call: dash}
    else: {call: ground_or_air}

  dash:
    doc: dash ready?
    if: {dash_ready: {cooldown_s: $dash_cooldown_s}}
    then:
      do:
        - dash_now
    else: {call: ground_or_air}

  ground_or_air:
    doc: on the ground?
    if: on_ground
    then: {call: edge}
    else: {call: in_air}

  edge:
    doc: the platform's edge (or a wall) close ahead?
    if: {edge_ahead: {lead_s: $edge_lead_s}}
    then:
      do:
        - hold_jump
        - look_ahead
    else: {call: fairy}

  fairy:
    doc: a fairy above ahead?
    if: {target_ahead: {class: $fairy_class, within_px: $fairy_within_px, above_px: $fairy_rise_px, below_px: -20}}
    then: {call: hop}
    else:
      do:
        - look_ahead

  hop:
    doc: does the platform go on (safe to hop)?
    if: surface_continues
    then:
      do:
        - hold_jump
        - look_ahead
    else:
      do:
        - look_ahead

  in_air:
    doc: a dash holding the altitude? (a press now would end it and start a rise)
    if: dashing
    then:
      do:
        - look_ahead
    else: {call: keys_in_air}

  keys_in_air:
    doc: jump key held?
    if: {key_held: {key: jump}}
    then: {call: holding}
    else: {call: falling}

  holding:
    doc: a fairy still above ahead? (keep holding through it)
    if: {target_ahead: {class: $fairy_class, within_px: $fairy_within_px, above_px: $fairy_rise_px, below_px: 0}}
    then: {call: float_on}
    else: {call: release}

  release:
    doc: the jump model - does releasing now land on the next platform?
    if: {release_lands: {clearance_px: $clearance_px, min_run_px: $min_run_px}}
    then:
      do:
        - release_jump
        - look_ahead
    else: {call: float_on}

  float_on:
    doc: does even the float fall short?
    if: {hold_falls_short: {clearance_px: $clearance_px}}
    then: {call: rejump}
    else:
      do:   # hold on: the next platform is not in sight yet, or holding reaches it
        - look_ahead

  falling:
    doc: released - does the fall land?
    if: {release_lands: {clearance_px: $clearance_px, min_run_px: 0}}
    then:
      do:
        - look_ahead
    else: {call: lost}

  lost:
    doc: a platform in sight to press for? (else press only when low in the frame)
    if: surface_ahead
    then: {call: rejump}
    else: {call: low}

  low:
    doc: falling low with nothing in sight?
    if: player_low
    then: {call: rejump}
    else:
      do:
        - look_ahead

  rejump:
    doc: a press left in the air?
    if: jumps_left
    then:
      do:
        - air_jump
        - look_ahead
    else: {call: air_dash}

  air_dash:
    doc: out of presses - the dash ready? (it holds the altitude, carries forward and gives a press back)
    if: {dash_ready: {cooldown_s: $dash_cooldown_s}}
    then:
      do:
        - dash_now
        - look_ahead
    else:
      do:
        - look_ahead
