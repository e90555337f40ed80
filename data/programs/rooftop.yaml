# The Cognitive Program for `rooftop` (paper, Figure 5a). Format: README.md in this folder.
task: rooftop
game: rooftop
description: >
  Look at the runner, sweep the gaze right along the roof, track the obstacle
  or the roof end until a jump can be made, jump, then look for the next edge.

parameters:
  fovea_px:       {type: number, bind: params.fovea_radius_px, default: 72, doc: fovea radius in frame px}
  speed_frames:   {type: int, bind: params.speed_frames, default: 15}
  crate_slow:     {type: number, default: 0.7, doc: "a crate reaching the runner on the roof takes 30% of its speed at once (game fact): the speed estimate follows at once (pixel agent: landed on a crate, jumped the next gap with the old speed and short)"}
  speed_baseline_frames: {type: int, default: 6, doc: "the speed tracker measures the playfield's move against the frame this many frames back first (a line end is good to a px or two: frame to frame that is 60-120 px/s)"}
  camera_settle_per_s: {type: number, default: 17.3, doc: "after a crate hit the camera closes on the runner's new speed by 25% a 60 Hz tick (game fact: lerp 15/s): the scroll follows at this rate, the runner at once"}
  run_accel:      {type: string, default: "533.3:64 853.3:42.67 1280:21.33 inf:8.53", doc: "the runner's acceleration (game fact, Flash: 30 px/s per s below 250 px/s, 20 below 400, 10 below 600, 4 above; prepared px = 2.133 game px): the tracked speed rises with it through frames with nothing to measure"}
  speed_lost_frames: {type: int, default: 4, doc: "the speed tracker relocks onto the median after this many frames with nothing in its window (a crate hit slows the runner 30% at once: at 20 frames the planner used the old speed for a third of a second)"}
  runner_class:   {type: int, bind: classes.runner, default: 0}
  crate_class:    {type: int, bind: classes.crate, default: 1}
  bomb_class:     {type: int, bind: classes.bomb, default: 2}
  gaze_step_px:   {type: number, default: 40, doc: gaze sweep per frame along a long roof}
  object_band_px: {type: number, default: 90, doc: objects are primed this far above platforms}
  lead_s:         {type: number, default: 0.12, doc: obstacles - jump at the latest this long before meeting it}
  gap_lead_s:     {type: number, default: 0.05, doc: gaps - jump at the latest this long before the back leaves the roof}
  comfort:        {type: number, default: 0.7, doc: obstacles - jump early once a press this short of the longest clears it}
  gap_comfort:    {type: number, default: 0.0, doc: gaps - 0 jumps at the last moment (lead_s before the edge)}
  land_runway_s:  {type: number, default: 0.25, doc: "gaps - land this long before the first crate on the next roof not passed, or past them all (0: crates there ignored)"}
  land_in_view:   {type: bool, default: false, doc: "gaps - ... and past it only before the next roof's end, or the last of it in view (seed 1015: a 350 ms press over a crate flew over the whole roof). Off: the oracle, seeds 1000-1099 fixed 16 ms, went 5,569 -> 5,274 m with it (49 games changed, 25 up, 24 down): landing before the crate and hitting it costs as much"}
  clearance_px:   {type: number, default: 8}
  runner_h_px:    {type: number, default: 0, doc: "the runner's height that must pass under a ceiling (0: 2 x runner_half_h, its art's 40 px). Its hitbox's 24 px let hops over crates pass in a hallway read 68 px high (oracle 6,401 -> 6,681 m, seeds 1000-1099 fixed 16 ms), but the pixel agent's ceiling deaths rose (virtual time, 76 games: 10 -> 16)"}
  hall_min_px:    {type: number, default: 76.8, doc: "gaps - a press that passes crates on a next roof with no ceiling seen keeps the head below the frame's top, or for a roof so high that the lowest hallway's ceiling (3 tiles, this far over it) would be out of view, below that (oracle seed 1012: a 250 ms press over two crates hit a hallway's unseen ceiling; 0: the frame's top always)"}
  bomb_half_w_px: {type: number, default: 51, doc: "obstacles - a landed bomb kills across its hitbox, 48 x 24 game px at the roof (game fact): 51 prepared px either side of its centre, wider than its 20 game px art (the C++ default 20 took the art: the oracle's jumps came down on the box's edges)"}
  bomb_h_px:      {type: number, default: 38, doc: "obstacles - ... and 24 game px up from the roof (38 prepared px; the C++ default 80 took the art's height)"}
  crate_h_px:     {type: number, default: 2, doc: "obstacles - a jump holds clearance_px over this height above the roof at a crate: its hitbox is its bottom 2 game px, so a hop clears it (0: the crate's art, 28 px: landed 66 px before one, no press rose so high in time and the runner ran into it). Oracle, seeds 1000-1099 fixed 16 ms: 5,569 -> 6,557 m (28 -> 12 px). 12 -> 2: a crate 3-5 frames ahead of a landing is hopped too (oracle, seeds 1000-1049 at fixed 16 ms: such hits 80 -> 22)"}
  hall_hop:       {type: bool, default: true, doc: "crates in a hallway - a hop may meet the ceiling (the game only ends the rise there), flown capped under it: no press fitted under a 3-tile hallway's ceiling with the runner's height and clearance, so every crate in one was run into (oracle, seeds 1000-1049 at fixed 16 ms: 133 of 465 crate hits; with it 1)"}
  hop_runway_s:   {type: number, default: 0.1, doc: "crates - a hop comes down this long before the next crate on the roof, or past it (0: the next crate ignored; 75 of 411 crate hits came right after a hop over the one before)"}
  tall_wall_px:   {type: number, default: 4, doc: "gaps - no next roof seen and a wall ahead reaching this near the frame's top: its roof is above the view, make the biggest jump with its apex at the wall"}
  wall_gap_s:     {type: number, default: 0.08, doc: "gaps - such a wall counts only this long past the roof end at the speed, or farther (the game's shortest gap takes 0.11 s): a hallway's ceiling block ends 8 game px past its floor, and its right side was taken for the next building's wall (pixel agent, seeds 1012, 1029)"}
  wall_edge_px:   {type: number, default: 56, doc: "gaps - such a wall this near the frame's right edge is not one yet: a hallway's window runs from its floor up past the view, and its floor is a platform only once 40 px of it are in view (oracle, seeds 1010, 1019, 1029, 1042: the biggest jump, into the hallway's ceiling; ceiling deaths 9 -> 3 of 50)"}
  unseen_gap_s:   {type: number, default: 0.6, doc: "gaps - no next roof seen and no wall up out of view: it starts within the widest gap (crossed in 0.5625 s at the speed it was made at), below the view's bottom"}
  low_hurry_px:   {type: number, default: 48, doc: "gaps - on ground about to sink this near the frame's bottom (a collapsing roof), jump at the first press that clears"}
  runner_max_x:   {type: number, default: 200, doc: the runner stays in the left fifth (prepared px; the camera keeps it near x=50)}
  runner_track_dx_px: {type: number, default: 12, doc: "the runner seen recently is a detection within this per frame unseen of its last x (the camera follows it; a prop voted runner scrolls 15+ px a frame)"}
  runner_half_h:  {type: number, default: 20, doc: runner centroid to feet (the CNN's centroid sits on the upper body)}
  on_roof_tol_px: {type: number, default: 14, doc: feet this close to the platform edge count as standing on it}
  crate_min_conf: {type: number, default: 0.45, doc: a crate detection needs this share of its cluster's votes (false ones 0.16-0.40)}
  bomb_min_conf:  {type: number, default: 0.75, doc: the same for bombs (real ones 0.8-1.0; debris of collapsing roofs 0.2-0.7)}
  next_wall_px:   {type: number, default: 80, doc: "a next roof with no wall under its start starts at a building's wall this near to its right (its top ran on into the skyline)"}
  end_trust_hold_px: {type: number, default: 6, doc: "a current roof's end this near the end hold (carried by the scroll) passes the far gate: a one-frame misreading near the runner held the true end off (pixel agent, seeds 1003, 1042: jumped 200-400 px early at a phantom end)"}
  end_hold_px:    {type: number, default: 4, doc: "the roof's end is held where the scroll carries the nearest reading two frames agree on (the top edge runs on into skyline tops)"}
  end_steady_share: {type: number, default: 0.6, doc: "a farther roof end moving steadily at this share of the scroll or more is believed (the tracked speed lags a crate hit's slowdown)"}
  next_walled_px: {type: number, default: 80, doc: "a reachable next edge with a building's wall under its start wins over higher ones without (fences and props on the next roof)"}
  hall_windows:   {type: bool, default: true, doc: "a vertical edge rising from the next roof's start is a hallway's window (its ceiling is often above the view): jumps inside stay under it"}
  min_gap_s:      {type: number, default: 0.1, doc: "a break in the roof's edge at its height, crossed in less than this at the scroll speed, is a prop standing on it (the game's shortest gap takes 0.11 s, and consecutive roofs never share a height)"}
  prop_px:        {type: number, default: 40, doc: "an edge over one twice as long, 12 to this many px under it, is a prop's top (a fence on the roof): the runner falls through it onto the roof, and the next roof is the one under it"}
  # Game facts: a next roof rises at most ceil(6 * min(1, vx/700)) tiles of 16
  # game px above the roof before it (generation.cpp; the jump limit grows
  # with the speed up to 700 game px/s). Prepared px: a tile is 25.6 px high,
  # and 700 game px/s is 1493 px/s.
  rise_tile_px:   {type: number, default: 25.6, doc: "a tile's height: no next roof rises more tiles above the current one than the speed allows (higher edges are a hallway's ceiling block, a facade, the skyline)"}
  rise_tiles:     {type: number, default: 6}
  rise_full_speed_px_s: {type: number, default: 1493}
  foreground_span: {type: number, default: 0.9, doc: "two upright edges spanning this share of the view's height, 20-80 px apart, are a foreground girder or bar (scroll factor 2-5): the speed's votes skip what lies between them, else the tracker relocks onto its rush (seed 1024 read 1586 px/s for 753 and jumped short)"}
  figure_platforms: {type: bool, default: true, doc: "edges the VH tagged ground (no dark ink at them: the city behind, or sky) are never roofs"}

# START: defaults, gaze at (h/2, w/3), prime the VH for the runner in the left third.
start:
  - set_gaze: {fx: 0.3333, fy: 0.5}
  - prime_region: {x0: 0, x1: 0.3333, floor: 0.25}

# Every frame: LOAD NEW FRAME, FEED-FORWARD PASS, EXTERNAL FUNCTIONS, then the tree.
frame:
  - load_new_frame
  - feed_forward_pass
  - external_functions:
      runner_class: $runner_class
      crate_class: $crate_class
      bomb_class: $bomb_class
      speed_frames: $speed_frames
      runner_half_h: $runner_half_h
      runner_max_x: $runner_max_x
      runner_track_dx_px: $runner_track_dx_px
      ground_tol_px: $on_roof_tol_px
      crate_min_conf: $crate_min_conf
      bomb_min_conf: $bomb_min_conf
      end_hold_px: $end_hold_px
      end_trust_hold_px: $end_trust_hold_px
      next_wall_px: $next_wall_px
      figure_platforms: $figure_platforms
      end_steady_share: $end_steady_share
      speed_lost_frames: $speed_lost_frames
      crate_slow: $crate_slow
      speed_baseline_frames: $speed_baseline_frames
      camera_settle_per_s: $camera_settle_per_s
      run_accel: $run_accel
      next_walled_px: $next_walled_px
      hall_windows: $hall_windows
      min_gap_s: $min_gap_s
      prop_px: $prop_px
      rise_tile_px: $rise_tile_px
      rise_tiles: $rise_tiles
      rise_full_speed_px_s: $rise_full_speed_px_s
      foreground_span: $foreground_span
  - call: play
  - update_fixation_history
  # Priming for the next frame: the runner's third, and a band on top of the platforms for objects.
  - prime_region: {x0: 0, x1: 0.3333, floor: 0.25}
  - prime_above_platforms: {band_px: $object_band_px}

methods:
  play:
    doc: runner found?
    if: {runner_found: {fovea_px: $fovea_px}}
    then: {call: on_roof}
    else:
      do:   # look for the runner where it must be
        - set_gaze: {fx: 0.3333, fy: 0.5}
        - inhibition: {on: true}

  on_roof:
    doc: is the runner on the roof?
    if: {runner_on_roof: {runner_half_h: $runner_half_h, tolerance_px: $on_roof_tol_px}}
    then: {call: obstacles}
    else:
      do:   # in the air (or the roof is not seen yet): look for the next edge
        - look_for_next_edge: {fovea_px: $fovea_px}

  obstacles:
    doc: crate or bomb on the roof?
    if: obstacle_on_roof
    then: {call: obstacle_jump}
    else: {call: roof_end}

  obstacle_jump:
    doc: jump over it?
    if: {should_jump: {target: obstacle, lead_s: $lead_s, comfort: $comfort, clearance_px: $clearance_px, bomb_class: $bomb_class, bomb_half_w: $bomb_half_w_px, bomb_h: $bomb_h_px, runner_half_h: $runner_half_h, crate_h_px: $crate_h_px, runner_h_px: $runner_h_px, hall_hop: $hall_hop, land_runway_s: $hop_runway_s}}
    then:
      do:
        - jump_over
        - expect: {predicate: runner_airborne, within_ms: 250}
        - look_for_next_edge: {fovea_px: $fovea_px}
    else:
      do:
        - inhibition: {on: false}
        - track: {target: obstacle}

  roof_end:
    doc: roof end in the fovea?
    if: {roof_end_in_fovea: {fovea_px: $fovea_px}}
    then: {call: gap_jump}
    else: {call: find_roof_end}

  find_roof_end:
    doc: is the roof's end in view? (look at it; else sweep the gaze right along the roof)
    if: roof_end_visible
    then:
      do:
        - inhibition: {on: false}
        - track: {target: roof_end}
    else:
      do:
        - inhibition: {on: true}
        - shift_gaze_right: {step_px: $gaze_step_px}

  gap_jump:
    doc: jump over the gap?
    if: {should_jump: {target: gap, lead_s: $gap_lead_s, comfort: $gap_comfort, clearance_px: $clearance_px, runner_half_h: $runner_half_h, crate_class: $crate_class, land_runway_s: $land_runway_s, low_hurry_px: $low_hurry_px, tall_wall_px: $tall_wall_px, wall_gap_s: $wall_gap_s, wall_edge_px: $wall_edge_px, unseen_gap_s: $unseen_gap_s, land_in_view: $land_in_view, runner_h_px: $runner_h_px, hall_min_px: $hall_min_px}}
    then:
      do:
        - jump_over
        - expect: {predicate: runner_airborne, within_ms: 250}
        - look_for_next_edge: {fovea_px: $fovea_px}
    else:
      do:
        - inhibition: {on: false}
        - track: {target: roof_end}
