#pragma once
// The catalog pipeline: validate -> track -> predict -> test -> confirm -> estimate -> report.
//
// It is synchronous and knows nothing of DDS or storage: argusd feeds it samples and persists
// what each step returns before acknowledging; `argus detect` feeds it file lines. One instance
// keeps the tracks of many objects; a caller that runs several threads gives each object to one
// instance only (per-object order matters).
//
// Confirmation (PipelineConfig::confirm, the default): a jump is held as *pending* until the
// object's next OD. If that OD continues the post-jump orbit, the jump was a maneuver (reported,
// confirmed); if it continues the old track, the jump OD was an outlier (TrackEvent "outlier",
// the track goes on from the old orbit); if neither, the object burned again, or went on
// burning, before that OD (two impulses with the jump OD between them, or one long burn through
// it, when one fit through the three ODs explains them: reported confirmed, status
// "confirmed-second-impulse" or "confirmed-burn-through-od"; the next OD that continues the orbit
// refits it once more, and the report goes out again under its report_id, its estimation block's
// "revision" saying with which OD and what it was before). If no such fit does, that OD is
// held too (PendingJump::next), and the OD after it decides: when it continues the held OD's
// orbit and a fit through all three post ODs explains them (two long burns need the third), a
// maneuver (status "confirmed-by-od-after-next"); otherwise the held OD is a cross-tag or the
// track is lost (TrackEvent "cross-tag", the track restarts at the held OD). TLE tracks read
// "neither" as the orbit moving on (a first set fitted across the burn, or the next burn of a
// campaign): the pending jump is reported as a maneuver (status "confirmed-old-orbit-left") and the
// new set's jump is held pending in turn. A pending jump whose object sends no OD within
// pending_timeout_s (flush_expired), or that is still pending when an offline input ends (finish),
// is reported as an unconfirmed maneuver (confirmed = false): never dropped (one that holds its
// next OD ends as the cross-tag above).
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "argus/io/records.hpp"
#include "argus/io/tle.hpp"
#include "argus/maneuver/jump_test.hpp"
#include "argus/maneuver/tle_jump.hpp"
#include "argus/pipeline/config.hpp"

namespace argus::pipeline {

// One OD of a track as the pipeline keeps it.
struct TrackOd {
  io::StateRecord od;          // in GCRF, covariance (if any) in GCRF
  std::optional<io::Tle> tle;  // the element set, when the OD came from a TLE
  std::string origin;          // where it came from ("file.jsonl:12", "dds")
};

// A jump waiting for the next OD to tell a maneuver from an outlier.
struct PendingJump {
  TrackOd jump;               // the OD that did not fit the track
  io::ManeuverReport report;  // estimated when the jump was seen; confirmed = false
  // The OD after the jump OD, when it continued neither orbit and no maneuver through the jump
  // OD explained the three ODs: held for the OD after it, which may confirm a maneuver that
  // needs all four (two long burns with the jump OD inside), or show a cross-tag.
  std::optional<TrackOd> next;
  // With `next`: the fit through the jump OD ending before `next` when it explained the three ODs
  // at the jump test's false-alarm probability but too poorly to report at once (a two-long-burn
  // maneuver may fit better with the OD after `next`). Reported if that OD shows no better one.
  std::optional<io::ManeuverReport> through_jump_od;
  // The newest OD held: `next`, else `jump`.
  const TrackOd& latest() const { return next ? *next : jump; }
};

// What the pipeline remembers of one object.
struct Track {
  std::string object_id;
  io::StateRecord last_od;  // the head: in GCRF, covariance (if any) in GCRF
  std::uint64_t accepted_count = 0;
  std::optional<io::Tle> last_tle;  // the head's element set, for TLE tracks
  std::string last_origin;
  std::deque<TrackOd>
      history;  // earlier accepted ODs, oldest first (PipelineConfig::history_length)
  std::optional<PendingJump> pending;
  // A report made at once about a jump OD from two post ODs (PipelineConfig::
  // revise_with_next_od): the head is its last post OD, the history holds its OD before and the
  // jump OD. The next OD that reaches the track takes it: refitted when that OD continues the
  // head's orbit, dropped otherwise.
  std::optional<io::ManeuverReport> revisable;
  // TLE tracks: the residuals of the last consistent element-set pairs, whose robust statistics
  // set this object's thresholds (maneuver::TleAdaptiveSettings).
  std::deque<maneuver::TleResidualSample> tle_residuals;
  std::uint64_t duplicate_count = 0;
  std::uint64_t outlier_count = 0;
};

// One decision about one OD pair, for `argus detect --explain` and the daemon's debug log.
struct Decision {
  std::string object_id;
  astro::Epoch previous_epoch;
  astro::Epoch epoch;
  // Which pair: "track" (head -> new OD), "post-jump" (pending jump OD -> new OD), "old-track"
  // (head before the pending jump -> new OD), "history" (an out-of-order OD against the history).
  std::string comparison = "track";
  maneuver::JumpTestResult test;               // both paths fill it (TLE: distance^2 as chi2)
  std::optional<maneuver::TleJumpResult> tle;  // the TLE path's details
  // "consistent" | "jump-pending" | "jump" (no-confirm) | "maneuver-confirmed" |
  // "maneuver-second-impulse" (the next OD after a second impulse) | "maneuver-burn-through-od"
  // (the next OD after a long burn the jump OD fell in) | "maneuver-confirmed-after-next" (the
  // OD after a held one, confirming a maneuver through both) | "outlier" | "cross-tag" |
  // "not-continued" | "out-of-order-consistent" | "out-of-order-inconsistent"
  std::string verdict;
};

// Everything one ingest produced. The caller stores reports, events and the updated track in
// one transaction, then publishes.
struct StepResult {
  bool accepted = false;  // the OD was taken into its track (as its head or as a pending jump)
  std::vector<io::ManeuverReport> reports;
  std::vector<io::TrackEvent> events;
  std::optional<Track> updated_track;
  std::vector<Decision> decisions;  // in the order they were made
};

class CatalogPipeline {
 public:
  explicit CatalogPipeline(PipelineConfig config);

  // Resume a track from the store (daemon restart).
  void restore_track(Track track);
  // Process one OD. `origin` says where it came from ("file.jsonl:12", "dds") for events.
  StepResult ingest(const io::StateRecord& od, const std::string& origin);
  // Process one TLE (object id: the catalog number in decimal): tested TLE-to-TLE in SGP4 space
  // against the track's previous element set.
  StepResult ingest_tle(const io::Tle& tle, const std::string& origin);

  // Reports as unconfirmed every pending jump whose OD is older than `now` minus the timeout
  // (OD time: argusd passes latest_epoch()). One result per track it changed.
  std::vector<StepResult> flush_expired(astro::Epoch now);
  // End of an offline input: every pending jump is reported as unconfirmed.
  std::vector<StepResult> finish();

  const Track* track(const std::string& object_id) const;
  std::size_t track_count() const { return tracks_.size(); }
  std::size_t pending_count() const;
  // The newest OD epoch ingested or restored (the catalog's clock); nullopt before any.
  std::optional<astro::Epoch> latest_epoch() const { return latest_epoch_; }
  const PipelineConfig& config() const { return config_; }

 private:
  StepResult ingest_od(TrackOd od);
  StepResult start_track(TrackOd od);
  StepResult compare_with_track(Track& track, TrackOd od);
  StepResult check_against_history(Track& track, const TrackOd& od);
  StepResult resolve_pending(Track& track, TrackOd od);
  // resolve_pending for a pending jump that holds its next OD: `od` is the OD after that.
  StepResult resolve_after_next(Track& track, PendingJump pending, TrackOd od);
  // A pending jump's held OD (PendingJump::next) with no maneuver through the OD after it: the
  // fit through the jump OD ending before the held OD is reported if it explained the ODs
  // (PendingJump::through_jump_od), else the held OD is a cross-tag. The track goes on from the
  // held OD either way.
  void settle_held_od(Track& track, PendingJump pending, StepResult& result) const;
  // The TrackEvent of a cross-tag: `next` continued neither the track before `jump` nor `jump`.
  io::TrackEvent cross_tag_event(const TrackOd& jump, const TrackOd& next,
                                 const Decision& old_track, const Decision& post_jump) const;
  // The pending jump of `track` becomes an unconfirmed maneuver report; the track goes on from
  // the jump OD. `why`: "timeout" | "end-of-input".
  void report_unconfirmed(Track& track, const std::string& why, StepResult& result);
  void advance_head(Track& track, TrackOd od) const;
  Decision test_pair(const TrackOd& from, const TrackOd& to, std::string comparison,
                     const Track& track) const;
  // A consistent TLE pair's residuals join the track's noise window.
  void remember_tle_pair(Track& track, const Decision& consistent) const;
  // The provisional estimate made when a jump is seen: the orbit-intersection impulse (cheap,
  // held with the pending jump), and the report's detection block.
  io::ManeuverReport estimate_maneuver(const TrackOd& before, const TrackOd& after,
                                       const Decision& decision) const;
  // The estimate a report goes out with (config.refine_estimates): seed 001's first guesses for
  // every model, refined by Ceres against `before` and every post-maneuver OD in `after` (the
  // jump OD, and the confirming OD when there is one), the model chosen by BIC. Replaces the
  // report's model, burns, fit, alternatives and post state, and records how in its
  // "estimation" block; a failed refinement keeps the provisional estimate and says why. TLE
  // pairs keep the provisional estimate (TLEs carry no covariance to weigh a fit with).
  // With BurnPlacement::StraddlingFirstPostOd (`after` holds the jump OD, the next one and
  // perhaps the OD after that), the maneuver has the jump OD inside it and ends before the next
  // one: two impulses with the jump OD between them, or one long burn the jump OD falls in, the
  // only models fitted, from maneuver::straddling_impulse_starts and straddling_long_burn_starts;
  // with a third post OD also two long burns (their 12 parameters need it for a degree of
  // freedom).
  // BurnPlacement::RevisingStraddling: the same, from the report's own burns (made with the
  // first two post ODs) and the starts of the other models they give, for revise_with_next_od.
  enum class BurnPlacement { BeforeFirstPostOd, StraddlingFirstPostOd, RevisingStraddling };
  void refine_estimate(io::ManeuverReport& report, const TrackOd& before,
                       const std::vector<const TrackOd*>& after,
                       BurnPlacement placement = BurnPlacement::BeforeFirstPostOd) const;
  // refine_estimate, then add_reentry_prediction.
  void finish_estimate(io::ManeuverReport& report, const TrackOd& before,
                       const std::vector<const TrackOd*>& after) const;
  // When the report's post-maneuver orbit has its perigee below the entry interface (a de-orbit,
  // a failed raise), its "reentry" block: seed 000's prediction of where and when the object
  // comes down (libs/entry reentry_prediction.hpp), with the drag of the last OD in `after`.
  void add_reentry_prediction(io::ManeuverReport& report,
                              const std::vector<const TrackOd*>& after) const;
  // Whether a report refined with BurnPlacement::StraddlingFirstPostOd explains its ODs: a fit
  // (converged or at its iteration limit) whose chi-square is under the upper-tail quantile
  // `p` for the fit's degrees of freedom.
  bool explains_its_ods(const io::ManeuverReport& report, double p) const;
  // The pending jump's report refined as a maneuver with its jump OD inside, ended before
  // `next` (BurnPlacement::StraddlingFirstPostOd), when that fit explains the three ODs at the
  // jump test's false-alarm probability; none otherwise, or when estimates are not refined.
  std::optional<io::ManeuverReport> maneuver_about_jump_od(const TrackOd& before,
                                                           const PendingJump& pending,
                                                           const TrackOd& next) const;
  // The track's revisable report refitted with `od`, the OD after its last post OD, which
  // continues that orbit: the report again (same report_id) with three post ODs, its
  // "estimation" block saying so in "revision", when that fit explains the ODs; none otherwise.
  std::optional<io::ManeuverReport> revise_with_next_od(const Track& track,
                                                        const io::ManeuverReport& report,
                                                        const TrackOd& od) const;
  // `through` (from maneuver_about_jump_od) confirmed by `next`: reported, the decisions' verdicts
  // set, the track's head moved on through `jump` to `next`.
  void report_maneuver_about_jump_od(Track& track, TrackOd jump, TrackOd next,
                                     io::ManeuverReport through, Decision& post_jump,
                                     Decision& old_track, StepResult& result) const;

  // The epoch (TAI ns) of the track's pending jump OD, if it has one.
  static std::optional<std::int64_t> pending_epoch_tai_ns(const Track& track);
  // Brings pending_by_epoch_ in step with `track`, whose pending jump had the epoch `before`
  // (nullopt: none) when the change began.
  void reindex_pending(const Track& track, std::optional<std::int64_t> before);
  // The ids of the tracks with a pending jump whose OD is older than `now` minus the timeout
  // (with nullopt, of every track with a pending jump), in id order, the order of tracks_.
  std::vector<std::string> pending_ids(std::optional<astro::Epoch> now) const;
  // report_unconfirmed for each of these tracks, one result per track, in the order given.
  std::vector<StepResult> report_pending(const std::vector<std::string>& ids,
                                         const std::string& why);

  PipelineConfig config_;
  maneuver::JumpDetector detector_;
  maneuver::TleJumpDetector tle_detector_;
  std::map<std::string, Track, std::less<>> tracks_;
  // (pending jump epoch in TAI ns, object id) of every track with a pending jump, oldest first:
  // flush_expired, which argusd calls after every batch, and pending_count then cost
  // O(pending), not a walk over every track. Those two walks were 10 % of argusd's CPU with
  // 50 000 tracks (tools/bench/e2e_bench.sh, perf).
  std::set<std::pair<std::int64_t, std::string>> pending_by_epoch_;
  std::optional<astro::Epoch> latest_epoch_;
};

// A TrackEvent for an input that failed before it became a record (a bad JSON line, a DDS sample
// that did not convert).
io::TrackEvent make_rejection_event(std::string object_id, std::string reason, std::string detail,
                                    std::string origin);

// Deterministic report id: the same object and OD pair always give the same id, so a replayed
// input upserts instead of duplicating.
std::string make_report_id(const std::string& object_id, astro::Epoch before, astro::Epoch after);

// The pipeline-private part of a track (history, pending jump, TLE, counters) as JSON text, for
// the store's pipeline_state_json column, and back. kTrackStateVersion names the layout;
// restoring a state of version 0 (written before issue 4: an empty object) gives a track
// without history; version 1 has no TLE noise window (tle_residuals, added in version 2): it
// restarts empty. The text is one JSON object; its members may come in any order.
inline constexpr int kTrackStateVersion = 2;
std::string track_state_json(const Track& track);
// Fills the pipeline-private members of `track` (whose object_id, last_od and accepted_count
// the caller set) from `state`. Throws std::invalid_argument when it cannot be read.
void restore_track_state(Track& track, const nlohmann::json& state, int version);

}  // namespace argus::pipeline
