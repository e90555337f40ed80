# The Cognitive Program for Chromium's dino game (chrome://dino), played
# through the screen. Format: README.md in this folder. Prepared-frame pixels
# (the 600x150 canvas becomes 1024x256: 1.707 px per canvas px).
task: dino
game: dino
description: >
  Track the dino at the left, look ahead along the ground, judge the next
  obstacle's kind, height and distance against the measured speed: jump over
  cacti and low birds so that their passage is centred in the jump, drop fast
  (Down) once they are behind, duck under mid-height birds until they have
  passed, stay on the ground under high ones. When the world has stood still for longer
  than the game ignores keys after a crash (1200 ms), restart with Space.

parameters:
  dino_class:    {type: int, default: 0}
  cactus_class:  {type: int, default: 1}
  bird_class:    {type: int, default: 2}
  speed_frames:  {type: int, default: 8, doc: speed samples (each tracked obstacle's step) the speed is the median of}
  mid_s:         {type: number, default: 0.27, doc: centre the obstacle's passage this long after the take-off (a full jump clears the tallest cactus from 0.08 to 0.47 s)}
  duck_lead_s:   {type: number, default: 0.25, doc: duck this long before a mid-height bird arrives (0.12 was late at top speed with frames 60-120 ms apart in session 9)}
  restart_ms:    {type: number, default: 1300, doc: still this long means crashed or not started (restart)}
  ahead_px:      {type: number, default: 300, doc: gaze this far ahead of the dino along the ground}
  score_band:    {type: number, default: 0.15, doc: rows of the score as a fraction of the height (it flashes every 100 points)}

# START: look at the ground ahead of the dino; prime everything below the score.
start:
  - set_gaze: {fx: 0.35, fy: 0.8}
  - prime_region: {x0: 0, x1: 1, y0: $score_band, y1: 1, floor: 0.05}

frame:
  - load_new_frame
  - feed_forward_pass
  - dino_external_functions:
      dino_class: $dino_class
      cactus_class: $cactus_class
      bird_class: $bird_class
      speed_frames: $speed_frames
  - call: play
  - update_fixation_history
  # The score flashes and blanks every 100 points: keep AIM's attention below it.
  - prime_region: {x0: 0, x1: 1, y0: $score_band, y1: 1, floor: 0.05}

methods:
  play:
    doc: has the world stood still (crashed, or not started)?
    if: {world_still: {for_ms: $restart_ms}}
    then:
      do:
        - restart
        - set_gaze: {fx: 0.35, fy: 0.8}
    else: {call: running}

  running:
    doc: dino found?
    if: dino_found
    then: {call: duck_under}
    else:
      do:   # look for it where it runs
        - set_gaze: {fx: 0.06, fy: 0.8}

  duck_under:
    doc: a mid-height bird about to arrive, or still above?
    if: {obstacle_coming: {kind: duck, duck_lead_s: $duck_lead_s, dino_class: $dino_class, cactus_class: $cactus_class, bird_class: $bird_class}}
    then:
      do:
        - dino_duck
        - look_ahead: {ahead_px: $ahead_px}
    else: {call: in_air}

  in_air:
    doc: is the dino in the air?
    if: dino_airborne
    then: {call: falling}
    else: {call: jump_over}

  falling:
    doc: is the obstacle of this jump behind the dino?
    if: obstacle_cleared
    then:
      do:   # the speed drop: down three times as fast, ready for the next obstacle
        - dino_drop
        - look_ahead: {ahead_px: $ahead_px}
    else:
      do:
        - look_ahead: {ahead_px: $ahead_px}

  jump_over:
    doc: a cactus or low bird due now (its passage centred in a full jump)?
    if: {obstacle_coming: {kind: jump, mid_s: $mid_s, dino_class: $dino_class, cactus_class: $cactus_class, bird_class: $bird_class}}
    then:
      do:
        - dino_jump
        - expect: {predicate: dino_airborne, within_ms: 250}
        - look_ahead: {ahead_px: $ahead_px}
    else:
      do:
        - look_ahead: {ahead_px: $ahead_px}
