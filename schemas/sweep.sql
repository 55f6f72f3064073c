-- SQLite schema of a sweep database (results/NAME.db). Embedded in the `amoeba` binary at
-- configure time; bump schema_version.version whenever a table changes.
-- One writer (the orchestrator, holding NAME.db.lock); readers use WAL snapshots.

CREATE TABLE IF NOT EXISTS schema_version (
  version INTEGER NOT NULL
);

-- The sweep file as last given to `amoeba sweep`, and its per-point limits.
CREATE TABLE IF NOT EXISTS sweep (
  id          INTEGER PRIMARY KEY CHECK (id = 1),
  name        TEXT NOT NULL,
  source_path TEXT NOT NULL,          -- the sweep file (absolute)
  sweep_json  TEXT NOT NULL,          -- its content
  runs_dir    TEXT NOT NULL,          -- folder of the per-point run directories
  timeout_s   REAL NOT NULL,          -- wall seconds per attempt
  max_retries INTEGER NOT NULL,       -- extra attempts after a crash, timeout or instability
  updated_at  TEXT NOT NULL
);

-- The orchestrator currently (or last) working on this database.
CREATE TABLE IF NOT EXISTS orchestrator (
  id             INTEGER PRIMARY KEY CHECK (id = 1),
  pid            INTEGER,             -- NULL once it stopped
  host           TEXT NOT NULL,
  command        TEXT NOT NULL,       -- sweep | resume | reclassify
  workers        INTEGER NOT NULL,
  engine_version TEXT NOT NULL,
  started_at     TEXT NOT NULL,
  stopped_at     TEXT
);

-- One row per point: the lifecycle, the outcome of the last attempt, the analysis and its
-- provenance. state: pending -> running -> analyzing -> finished, or failed;
-- interrupted = stopped cleanly with a checkpoint, continued by `amoeba resume`.
CREATE TABLE IF NOT EXISTS points (
  point_id           TEXT PRIMARY KEY,   -- FNV-1a 64 of the canonical resolved scene
  ordinal            INTEGER NOT NULL,   -- enumeration order (first seen)
  kC                 REAL,               -- /mechanics/kC of the scene
  k_sigma            REAL,               -- /mechanics/k_sigma
  profile            TEXT,               -- /initial/profile (JSON text if not a string)
  axes_json          TEXT NOT NULL,      -- {pointer: value} of every swept axis
  scene_json         TEXT NOT NULL,      -- the resolved scene handed to the engine
  sim_end            REAL,               -- /time/end, for throughput and ETA
  preset             TEXT,               -- accuracy preset the point runs at: the scene's, or the
                                         -- next finer one after a numerical instability (NULL:
                                         -- the scene names none). Added in schema version 2.
  ended_by           TEXT,               -- how the finished run ended: end (its time.end),
                                         -- settled (stopped early, class settled), extended
                                         -- (undetermined at time.end, run on until a class),
                                         -- cap (still undetermined at run_length.extend_to).
                                         -- Added in schema version 3.
  t_reached          REAL,               -- simulated time the finished run reached (s)
  state              TEXT NOT NULL DEFAULT 'pending'
                     CHECK (state IN ('pending','running','analyzing','finished','failed','interrupted')),
  attempts           INTEGER NOT NULL DEFAULT 0,
  run_dir            TEXT NOT NULL,
  worker_pid         INTEGER,            -- process group leader while running/analyzing
  sim_status         TEXT,               -- finished|paused|unstable|ill_posed|out_of_memory|crashed|timeout|bad_scene|interrupted|disk_full
                                         -- (paused: a run in pieces whose look failed)
  exit_code          INTEGER,            -- of the last engine process (negative: signal)
  reason             TEXT,               -- why the last attempt did not finish
  log_tail           TEXT,               -- tail of its stderr
  wall_seconds       REAL,               -- of the successful simulation
  engine_version     TEXT,               -- build that simulated the point
  classifier_version TEXT,
  motility_class     TEXT,
  margin             REAL,
  shape              TEXT,
  rd_pattern         TEXT,
  rd_period          REAL,
  mean_speed         REAL,
  net_displacement   REAL,
  mean_elongation    REAL,
  mean_polarity      REAL,
  analysis_json      TEXT,               -- full `amoeba analyze` output
  created_at         TEXT NOT NULL,
  updated_at         TEXT NOT NULL
);

CREATE INDEX IF NOT EXISTS points_state ON points (state);

-- The task of each point in flight (state running or analyzing), on either backend. Added
-- without a version bump: a database of an earlier build gains the empty table when opened.
-- A task's result file echoes its launch; it is applied only while this row still names that
-- launch, and the row goes in the same transaction as the point's new state, so each
-- attempt's result is applied at most once.
CREATE TABLE IF NOT EXISTS tasks (
  point_id      TEXT PRIMARY KEY REFERENCES points (point_id),
  launch        TEXT NOT NULL,        -- the submission it belongs to (Slurm job name amoeba-LAUNCH)
  slot          INTEGER NOT NULL,     -- its Slurm array index (local: 0)
  backend       TEXT NOT NULL CHECK (backend IN ('local', 'slurm')),
  handle        TEXT,                 -- local: worker pid; Slurm: JOBID_INDEX, once submitted
  analysis_only INTEGER NOT NULL,     -- 1: reclassify (analyse only)
  started_at    TEXT NOT NULL
);

-- What a person saw in a finished point's movie and plots (`amoeba labels serve`): a class
-- (the five, or unsure) and a shape (the seven, or unsure), checked by the server against the
-- analysis' own lists. Rows are never replaced: another labeller or a changed mind is a new
-- row, and the latest row per (point, labeller) counts. Added without a version bump, like
-- `tasks`: a database of an earlier build gains the empty table when next opened to write.
CREATE TABLE IF NOT EXISTS labels (
  label_id    INTEGER PRIMARY KEY,
  point_id    TEXT NOT NULL REFERENCES points (point_id),
  class       TEXT NOT NULL,
  shape       TEXT NOT NULL,
  note        TEXT NOT NULL DEFAULT '',
  labeller    TEXT NOT NULL CHECK (length(labeller) > 0),
  labelled_at TEXT NOT NULL            -- UTC, ISO 8601 (YYYY-MM-DDTHH:MM:SSZ)
);

CREATE INDEX IF NOT EXISTS labels_point ON labels (point_id, labeller, label_id);

-- Replicates (axis `replicates`: points that differ only in /seed, the seed of the initial
-- noise) form one cell of the diagram. Per cell and outcome (its motility class, or failed /
-- unfinished): how many of its replicates ended so, and the fraction. A view, so it is never
-- out of date; added without a version bump (a database gains it when next opened to write).
CREATE VIEW IF NOT EXISTS class_frequencies AS
SELECT profile, kC, k_sigma, cell_axes, outcome, runs,
       SUM(runs) OVER (PARTITION BY cell_axes) AS replicates,
       CAST(runs AS REAL) / SUM(runs) OVER (PARTITION BY cell_axes) AS frequency
FROM (SELECT profile, kC, k_sigma, json_remove(axes_json, '$."/seed"') AS cell_axes,
             CASE WHEN state = 'finished' AND motility_class IS NOT NULL THEN motility_class
                  WHEN state = 'failed' THEN 'failed' ELSE 'unfinished' END AS outcome,
             COUNT(*) AS runs
      FROM points GROUP BY cell_axes, outcome);

-- Version 2 added points.preset, version 3 points.ended_by and points.t_reached; an older
-- database is upgraded when a sweep, resume or reclassify opens it (store.cpp).
INSERT INTO schema_version (version) SELECT 3 WHERE NOT EXISTS (SELECT 1 FROM schema_version);
