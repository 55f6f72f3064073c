#pragma once
// Every threshold of the classification, the RD-pattern detector and the shape labels, in one
// place. Change a default here and bump kClassifierVersion: rows in a sweep database record the
// version that produced them. results/analysis.md explains each rule.
namespace amoeba::analysis {

// 2: a run whose rules do not hold is "undetermined" (nearest_class keeps the closest rule).
// 3: circular_max_turning_cv 0.5 -> 1.0, from the labelled set of real runs (a circular runner
//    whose velocity turns in steps has a rate cv of ~0.8; rare turns give cv well above 1).
// 4: stationary when every trajectory point lies inside the cell for at least half of the
//    window (the time-mean footprint), chosen with the first four held-out batches in view,
//    whose labeller read the paper's definition that way.
// 5: back to version 3's rules, on the fifth held-out batch alone (labelled after version 4
//    was fixed, it agreed with version 3's rules on 40 of 47 and with version 4's on 34).
// 6: version 4's rules again. The three batches labelled after both rule sets were fixed
//    (110 runs) agree with version 4's on 88 and with version 3's on 83: blind labellers read
//    the paper's "remains entirely inside the cell" as "fits within the cell's outline" more
//    often than as "inside the cell of every moment" (classifier-labelled.md).
inline constexpr const char* kClassifierVersion = "6";

struct Thresholds {
  // --- window -------------------------------------------------------------------------------
  double window = 1000;  // s: analyse the last `window` seconds (whole run if shorter)
  // s: ignore snapshots after this time, so one long run answers "what class after T s" for
  // several T (the accuracy study's run-length axis). Infinite: the whole run.
  double until = 1.0 / 0.0;
  int min_samples = 8;  // snapshots needed in the window
  // The class timeline (timeline.hpp): windows of this span, one starting every step.
  double timeline_window = 300;  // s
  double timeline_step = 50;     // s

  // --- RD pattern of the cortex (from the first angular mode of the cortex activator) -------
  double pattern_min_polarity = 0.1;         // mean |P| below this: pattern "none"
  double rotation_min_turns = 1.0;           // rotation: the patch goes round at least once ...
  double rotation_min_steadiness = 0.8;      // ... advancing the same way in this fraction of steps
  double rotation_max_magnitude_cv = 0.35;   // ... with |P| roughly steady (std / mean)
  int oscillation_min_reversals = 4;         // oscillation: projected P changes sign this often ...
  double oscillation_max_interval_cv = 0.3;  // ... at regular intervals (std / mean) ...
  double oscillation_max_dip_ratio = 0.5;    // ... with |P| at a reversal / median |P| below this
  double static_turn_rate = 0.01;        // rad/s: a patch direction turning slower counts as static
  double polarisation_min_static = 0.7;  // polarisation: fraction of static steps

  // --- motility classes ---------------------------------------------------------------------
  // stationary: every trajectory point inside the cell (the disc of its area) for at least
  // this fraction of the window (the footprint reading of the paper's definition) ...
  double stationary_min_time_inside = 0.5;
  // ... or, with stationary_literal, phi >= stationary_phi at every trajectory point in every
  // snapshot (the literal reading: versions 1-3 and 5). classifier-check scores both.
  bool stationary_literal = false;
  double stationary_phi = 0.5;
  double circular_min_turns = 1.0;       // circular runner: velocity turns round at least once ...
  double circular_max_turning_cv = 1.0;  // ... turning most of the time (std / |mean|) ...
  double circular_max_vacf_min = -0.5;   // ... and the VACF swings negative (~ cos(omega tau))
  double persistent_min_straightness = 0.9;  // persistent runner: net / path length ...
  double persistent_min_vacf = 0.5;          // ... and the VACF stays above this at all lags
  // alternating runner: the oscillation conditions above (regular polarity reversals with dips)
  double run_and_turn_min_static = 0.6;  // run-and-turn: static patch for this fraction of steps
  double max_lag_fraction = 0.5;         // VACF lags up to this fraction of the window

  // --- shape labels (contour of phi = 1/2 in the frame of the motion) -----------------------
  int contour_rays = 64;
  double dumbbell_max_solidity = 0.9;          // area / convex-hull area: a waist
  double keratocyte_min_rear_fullness = 0.85;  // rear chord / widest chord: a straight rear ...
  double keratocyte_min_aspect = 1.2;          // ... on a cell wider than long
  double fan_min_taper = 1.4;                  // front chord / rear chord: a broad front ...
  double fan_min_aspect = 1.0;                 // ... at least as wide as long
  double egg_min_taper = 1.2;                  // one end broader (either way round)
  double circular_max_elongation = 0.25;       // E = log2(a/b) below this: circular
  double stadium_min_rectangularity = 0.86;    // area / (length x width): straight flanks ...
  double stadium_min_elongation = 0.5;         // ... on an elongated cell; otherwise oval
  double frame_min_speed_fraction = 0.05;      // below this fraction of the mean speed the frame
                                               // follows the polarity instead of the velocity
};

}  // namespace amoeba::analysis
