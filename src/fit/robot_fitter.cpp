#include "sphereguard/fit/robot_fitter.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "sphereguard/common/error.h"
#include "sphereguard/fit/congruence.h"
#include "sphereguard/fit/coverage_samples.h"
#include "sphereguard/fit/joint_sweep.h"
#include "sphereguard/fit/mirror.h"
#include "sphereguard/common/parallel_for.h"

namespace sg::fit {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Budget share of the cheap fits that compare sphere counts (allocation by need, tolerance):
// their ranking of the counts is what limits the allocation (docs/fit_experiments.md).
constexpr double kTrialEffort = 0.5;

// Everything known about one link while the robot is fitted.
struct LinkJob {
  std::string link;
  int arm = -1;                  // index into RobotFitOptions::arms; -1: a body link
  std::optional<geometry::MeshShape> shape;
  LinkFitOptions fitter_options;        // set by prepareFitters
  std::unique_ptr<LinkFitter> fitter_;  // built on first use (a copy may never need one)
  std::map<int, LinkFit> fits;   // final fits by sphere count
  std::map<int, LinkFit> trials; // cheap fits by count, a chain 1, 2, ..., to allocate by need
  int count = 0;                 // allocated
  bool fixed_count = false;      // set by an override
  double seconds = 0;            // time spent on this link's fits
  std::string skip_reason;       // non-empty: no geometry (nothing to cover)
  int mirror_of = -1;            // index of the job whose spheres are mirrored here
  // Index of an earlier job whose body is this one's mesh moved (the other finger), and the
  // motion from its frame to this one's: with the same count, its fit is this one's.
  int copy_of = -1;
  Eigen::Isometry3d from_copied = Eigen::Isometry3d::Identity();

  LinkFitter& fitter() {
    if (!fitter_) {
      const auto t0 = Clock::now();
      fitter_ = std::make_unique<LinkFitter>(*shape, fitter_options);
      seconds += secondsSince(t0);
    }
    return *fitter_;
  }
  MirrorPair mirror_pair;
  MirrorPlane mirror_plane;

  const LinkFit& fitFor(int n) {
    auto it = fits.find(n);
    if (it != fits.end()) return it->second;
    // A fit with one sphere fewer, when there is one, adds a start that splits its widest sphere.
    auto fewer = fits.find(n - 1);
    const std::vector<Sphere>* warm = fewer != fits.end() ? &fewer->second.spheres : nullptr;
    const auto start = Clock::now();
    LinkFit fit = fitter().fit(n, warm);
    seconds += secondsSince(start);
    return fits.emplace(n, std::move(fit)).first->second;
  }
  // The final fit for n spheres: the best full fit with at most n (n spheres can always do
  // what fewer did, and the optimizer does not always find that).
  const LinkFit& bestFitUpTo(int n) {
    const LinkFit* best = &fitFor(n);
    for (const auto& [k, fit] : fits)
      if (k < n && fit.score < best->score) best = &fit;
    return *best;
  }
  double fittedScore(int n) { return bestFitUpTo(n).score; }
  const LinkFit& trialFor(int n) {
    auto it = trials.find(n);
    if (it != trials.end()) return it->second;
    const std::vector<Sphere>* warm = n > 1 ? &trialFor(n - 1).spheres : nullptr;
    const auto start = Clock::now();
    LinkFit fit = fitter().fit(n, warm, kTrialEffort);
    seconds += secondsSince(start);
    return trials.emplace(n, std::move(fit)).first->second;
  }
  // Cheap fits are noisy: a count is credited with the best fit of any count up to it
  // (n spheres can always do what n-1 did), by the objective's score (allocation) or by
  // excess volume alone (--tolerance, which bounds the excess ratio).
  double trialBest(int n, double LinkFit::*value) {
    double best = trialFor(n).*value;
    for (int k = 1; k < n; ++k) best = std::min(best, trialFor(k).*value);
    return best;
  }
  double trialScore(int n) { return trialBest(n, &LinkFit::score); }
  // What one more sphere is worth, looking two ahead so a count that gains only with the
  // next one is not starved.
  double gain() {
    return std::max(trialScore(count) - trialScore(count + 1), 0.5 * (trialScore(count) - trialScore(count + 2)));
  }
};

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The cheap fits rank counts roughly: starting from their allocation, move one sphere at a
// time from the link that loses least by giving one up to the link that gains most by
// taking one, judged on full fits (the ones that will be used), while that lowers the total
// excess. Each step fits only the counts next to the new ones, two links at once.
void exchangeByFullFits(const std::vector<LinkJob*>& free, int threads) {
  if (free.size() < 2) return;
  auto prefetch = [&](const std::vector<LinkJob*>& jobs) {
    parallelFor(jobs.size(), threads, [&](size_t i) {
      LinkJob& job = *jobs[i];
      for (int n = std::max(1, job.count - 1); n <= job.count + 1; ++n) job.fittedScore(n);
    });
  };
  prefetch(free);
  // Each move lowers the total; the cap only bounds the time on pathological noise.
  const int max_moves = 4 * static_cast<int>(free.size());
  for (int move = 0; move < max_moves; ++move) {
    size_t taker = 0, giver = 0;
    double gain = -1, loss = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < free.size(); ++i) {
      LinkJob& job = *free[i];
      const double g = job.fittedScore(job.count) - job.fittedScore(job.count + 1);
      if (g > gain) {
        gain = g;
        taker = i;
      }
    }
    for (size_t i = 0; i < free.size(); ++i) {
      LinkJob& job = *free[i];
      if (i == taker || job.count <= 1) continue;
      const double l = job.fittedScore(job.count - 1) - job.fittedScore(job.count);
      if (l < loss) {
        loss = l;
        giver = i;
      }
    }
    if (!(gain > loss)) break;
    free[taker]->count += 1;
    free[giver]->count -= 1;
    prefetch({free[taker], free[giver]});
  }
}

// By need: each link starts with one sphere; the next spheres go, two at a time to two
// different links (so both cores work), where they lower the score most (LinkFit::score:
// the excess volume, plus the protrusion price under FitObjective::Balanced).
void allocateByNeed(std::vector<LinkJob*> group, int budget, int threads) {
  std::vector<LinkJob*> free;
  for (auto* job : group) {
    if (job->fixed_count) continue;
    job->count = 1;
    free.push_back(job);
  }
  if (free.empty()) return;
  int left = budget - static_cast<int>(free.size());
  parallelFor(free.size(), threads, [&](size_t i) { free[i]->trialScore(3); });
  while (left > 0) {
    std::vector<std::pair<double, size_t>> gains;
    for (size_t i = 0; i < free.size(); ++i) {
      LinkJob& job = *free[i];
      gains.emplace_back(job.gain(), i);
    }
    // Largest gain first; ties to the earlier link, so the result does not depend on timing.
    std::sort(gains.begin(), gains.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    const size_t take = std::min<size_t>({2, static_cast<size_t>(left), gains.size()});
    std::vector<LinkJob*> chosen;
    for (size_t t = 0; t < take; ++t) {
      free[gains[t].second]->count += 1;
      chosen.push_back(free[gains[t].second]);
    }
    left -= static_cast<int>(take);
    if (left > 0) parallelFor(chosen.size(), threads, [&](size_t i) { chosen[i]->trialScore(chosen[i]->count + 2); });
  }
  exchangeByFullFits(free, threads);
}

}  // namespace


std::vector<std::string> armBodies(const robot::RobotModel& model, const std::string& base, const std::string& tip) {
  std::vector<std::string> bodies;
  const kin::Chain chain = model.chain(base, tip);  // the loop below must not outlive it
  for (const auto& joint : chain.joints()) bodies.push_back(joint.link);
  return bodies;
}

std::vector<std::string> bodiesOutsideArms(const robot::RobotModel& model, const std::set<std::string>& arm_bodies,
                                           robot::GeometryKind kind) {
  std::vector<std::string> bodies;
  std::set<std::string> seen;
  for (const auto& link : model.links()) {
    const std::string body = model.movingAncestor(link.name).first;
    if (arm_bodies.count(body) || !seen.insert(body).second) continue;
    bool has_geometry = false;
    for (const auto& name : model.rigidBodyLinks(body))
      has_geometry = has_geometry || !model.link(name).geometry(kind).elements.empty();
    if (has_geometry) bodies.push_back(body);
  }
  return bodies;
}

geometry::MeshShape linkShape(const robot::RobotModel& model, const std::string& link, robot::GeometryKind kind) {
  const robot::Mesh mesh = model.rigidBodyMesh(link, kind);
  geometry::TriangleMesh triangles;
  triangles.vertices = mesh.vertices;
  triangles.triangles = mesh.triangles;
  if (triangles.empty())
    throw Error(ErrorKind::Geometry, model.urdfPath().string(), "link '" + link + "'",
                std::string("has no ") + robot::geometryKindName(kind) + " geometry");
  try {
    return geometry::MeshShape::build(triangles, link);
  } catch (const Error& e) {
    // Name the URDF and what the body is made of, not only the link: the user has to find
    // the file whose mesh is flat or encloses no volume.
    std::string sources;
    for (const auto& name : model.rigidBodyLinks(link))
      for (const auto& element : model.link(name).geometry(kind).elements)
        if (!element.source.empty())
          sources += (sources.empty() ? "" : ", ") +
                     (element.shape == robot::GeometryElement::Shape::Mesh
                          ? std::filesystem::path(element.source).filename().string()
                          : element.source);
    std::string what = e.what();
    if (what.rfind(link + ": ", 0) == 0) what.erase(0, link.size() + 2);
    throw Error(e.kind(), model.urdfPath().string(),
                "link '" + link + "' " + robot::geometryKindName(kind) + " geometry (" + sources + ")", what);
  }
}

namespace {

// One job per moving body in a stable order, arms first (base to tip), then the body links,
// each with its shape built (in parallel). A body without geometry has nothing to cover and
// is skipped (its job says why); geometry that is there but unusable (flat, enclosing no
// volume) must not silently go uncovered: linkShape's sg::Error(Geometry) ends the fit.
std::vector<LinkJob> linkJobs(const robot::RobotModel& model, const RobotFitOptions& options) {
  std::vector<LinkJob> jobs;
  std::set<std::string> seen;
  auto addLink = [&](const std::string& link, int arm) {
    const std::string body = model.movingAncestor(link).first;
    if (!seen.insert(body).second) return;
    jobs.emplace_back();
    jobs.back().link = body;
    jobs.back().arm = arm;
  };
  for (size_t a = 0; a < options.arms.size(); ++a)
    for (const auto& link : options.arms[a].links) addLink(link, static_cast<int>(a));
  for (const auto& link : options.body_links) addLink(link, -1);
  parallelFor(jobs.size(), options.threads, [&](size_t i) {
    LinkJob& job = jobs[i];
    if (model.rigidBodyMesh(job.link, options.geometry).empty()) {
      job.skip_reason = std::string("has no ") + robot::geometryKindName(options.geometry) + " geometry";
      return;
    }
    job.shape.emplace(linkShape(model, job.link, options.geometry));
  });
  return jobs;
}

// Mirroring: arms[1]'s jobs take arms[0]'s spheres when a plane maps one arm onto the other
// within the tolerance. What was found goes into `note`.
void planMirroring(const robot::RobotModel& model, const RobotFitOptions& options, std::vector<LinkJob>& jobs,
                   std::ostringstream& note) {
  if (options.arms.size() != 2) {
    note << "mirror: needs exactly two arms, fitted each link instead. ";
    return;
  }
  std::vector<MirrorPair> mirror_pairs;
  std::vector<int> first, second;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!jobs[i].shape) continue;
    if (jobs[i].arm == 0) first.push_back(static_cast<int>(i));
    if (jobs[i].arm == 1) second.push_back(static_cast<int>(i));
  }
  if (first.size() != second.size() || first.empty()) {
    note << "mirror: the arms have different link counts, fitted each link instead. ";
    return;
  }
  for (size_t j = 0; j < first.size(); ++j) {
    MirrorPair p;
    p.from = &*jobs[static_cast<size_t>(first[j])].shape;
    p.to = &*jobs[static_cast<size_t>(second[j])].shape;
    p.from_pose = model.zeroPose(jobs[static_cast<size_t>(first[j])].link);
    p.to_pose = model.zeroPose(jobs[static_cast<size_t>(second[j])].link);
    mirror_pairs.push_back(p);
  }
  const MirrorPlane plane = detectMirrorPlane(mirror_pairs);
  note.setf(std::ios::fixed);
  note.precision(4);
  note << "mirror plane n=(" << plane.normal.x() << ", " << plane.normal.y() << ", " << plane.normal.z()
       << ") d=" << plane.offset << " residual " << plane.residual * 1000 << " mm";
  if (plane.residual > options.mirror_tolerance) {
    note << " > " << options.mirror_tolerance * 1000 << " mm: not mirror images, fitted each arm. ";
    return;
  }
  note << ": " << options.arms[1].name << " mirrored from " << options.arms[0].name << ". ";
  for (size_t j = 0; j < first.size(); ++j) {
    LinkJob& to = jobs[static_cast<size_t>(second[j])];
    to.mirror_of = first[j];
    to.mirror_pair = mirror_pairs[j];
    to.mirror_plane = plane;
  }
}

// Bodies that are an earlier body's mesh moved (the two fingers of a gripper, the links of
// twin arms not mirrored): see LinkJob::copy_of. Each vertex within a micrometre (and a
// millionth of the body's size).
void findCopies(std::vector<LinkJob>& jobs) {
  for (size_t j = 0; j < jobs.size(); ++j) {
    if (!jobs[j].shape || jobs[j].mirror_of >= 0) continue;
    const double tolerance = 1e-6 * (1 + jobs[j].shape->bounds().sizes().norm());
    for (size_t i = 0; i < j; ++i) {
      if (!jobs[i].shape || jobs[i].mirror_of >= 0 || jobs[i].copy_of >= 0) continue;
      const auto motion = congruentTransform(jobs[i].shape->surface(), jobs[j].shape->surface(), tolerance);
      if (!motion) continue;
      jobs[j].copy_of = static_cast<int>(i);
      jobs[j].from_copied = *motion;
      break;
    }
  }
}

// The jobs that are fitted (not mirrored), each with its fitter options and the count an
// override fixes.
std::vector<LinkJob*> prepareFitters(const RobotFitOptions& options, std::vector<LinkJob>& jobs) {
  std::vector<LinkJob*> fitted;
  for (auto& job : jobs)
    if (job.shape && job.mirror_of < 0) fitted.push_back(&job);
  for (auto* job : fitted) {
    job->fitter_options = options.link;
    job->fitter_options.method = options.method;
    job->fitter_options.seed = linkSeed(options.seed, job->link);
    auto it = options.link_spheres.find(job->link);
    if (it != options.link_spheres.end()) {
      job->count = std::max(1, it->second);
      job->fixed_count = true;
    }
  }
  // Built here, in parallel, for every job but the copies when the counts are known: those
  // take their source's fit.
  std::vector<LinkJob*> built;
  for (auto* job : fitted)
    if (job->copy_of < 0 || options.budget != SphereBudget::PerLink) built.push_back(job);
  parallelFor(built.size(), options.threads, [&](size_t i) { built[i]->fitter(); });
  return fitted;
}

// Each arm is a group with the per-arm budget; the body links (not in an arm: torso, head,
// pedestal) together form one more group with the same budget. A fixed share per body link
// (an arm link's average, about one sphere) let one sphere of a torso dominate the robot's
// excess (demo at 10/arm: 0.92 of the cylinder model's).
void allocatePerArm(const RobotFitOptions& options, const std::vector<LinkJob*>& fitted) {
  auto fittedOfArm = [&](int arm) {
    std::vector<LinkJob*> group;
    for (auto* job : fitted)
      if (job->arm == arm) group.push_back(job);
    return group;
  };
  std::vector<std::vector<LinkJob*>> groups;
  for (size_t a = 0; a < options.arms.size(); ++a) groups.push_back(fittedOfArm(static_cast<int>(a)));
  if (auto body = fittedOfArm(-1); !body.empty()) groups.push_back(std::move(body));
  // The groups are allocated side by side, the workers shared among them: one arm's
  // allocation alone keeps two workers busy only part of the time.
  const int workers = workerCount(options.threads);
  const int per_group = std::max(1, workers / std::max(1, static_cast<int>(groups.size())));
  parallelFor(groups.size(), workers, [&](size_t g) {
    int budget = options.count;
    int free_links = 0;
    for (auto* job : groups[g]) {
      if (job->fixed_count)
        budget -= job->count;
      else
        ++free_links;
    }
    // Never fewer than one sphere per link, whatever the overrides took.
    allocateByNeed(groups[g], std::max(budget, free_links), per_group);
  });
}

// Every fitted job's sphere count under the budget.
void allocateCounts(const RobotFitOptions& options, const std::vector<LinkJob*>& fitted) {
  switch (options.budget) {
    case SphereBudget::PerLink:
      for (auto* job : fitted)
        if (!job->fixed_count) job->count = std::max(1, options.count);
      break;
    case SphereBudget::Total: {
      int budget = options.count;
      for (auto* job : fitted)
        if (job->fixed_count) budget -= job->count;
      allocateByNeed(fitted, budget, options.threads);
      break;
    }
    case SphereBudget::PerArm:
      allocatePerArm(options, fitted);
      break;
    case SphereBudget::Tolerance:
      parallelFor(fitted.size(), options.threads, [&](size_t i) {
        LinkJob& job = *fitted[i];
        if (job.fixed_count) return;
        const double volume = std::max(job.shape->volume(), 1e-18);
        int n = 1;
        while (n < options.max_spheres_per_link && job.trialBest(n, &LinkFit::excess_volume) / volume > options.tolerance) ++n;
        job.count = n;
      });
      break;
  }
}

// A body link sliding on a prismatic joint outside the arms (a finger): its spheres cover the
// joint's whole travel, since the controller sees the joint at 0.
void sweepFinger(const robot::RobotModel& model, LinkSpheres& out) {
  const robot::Link& top = model.link(out.link);
  const robot::Joint* joint = top.parent_joint.empty() ? nullptr : model.findJoint(top.parent_joint);
  if (joint == nullptr || joint->kind != robot::JointKind::Prismatic || !(joint->upper > joint->lower)) return;
  const JointSweep sweep = sweepAlongPrismaticJoint(out.spheres, joint->axis, joint->lower, joint->upper);
  out.spheres = sweep.spheres;
  out.metrics.n = static_cast<int>(out.spheres.size());
  out.swept_copies = sweep.copies;
  std::ostringstream text;
  text.precision(3);
  text << "covers " << joint->name << "'s travel [" << joint->lower << ", " << joint->upper << "] m: " << sweep.copies
       << " copies, radii +" << sweep.growth * 1000 << " mm (other metrics at q = 0)";
  out.note += (out.note.empty() ? "" : "; ") + text.str();
}

// A link's final spheres with their certification and metrics.
LinkSpheres finishLink(const robot::RobotModel& model, const RobotFitOptions& options, const LinkJob& job,
                       std::vector<Sphere> spheres, const std::string& method) {
  const auto t0 = Clock::now();
  LinkSpheres out;
  out.link = job.link;
  out.method = method;
  out.solid = job.shape->solidKind();
  if (!job.shape->closed())
    out.note = "surface not closed: inside tests use its convex hull";
  else if (job.shape->repair().filled_holes > 0)
    out.note = "surface open: closed by filling " + std::to_string(job.shape->repair().filled_holes) +
               (job.shape->repair().filled_holes == 1 ? " hole" : " holes");
  CertificationOptions certification = options.certification;
  certification.seed = linkSeed(options.seed ^ 0xC3A5C85C97CB3127ull, job.link);
  const CertificationReport report = certifyCoverage(*job.shape, spheres, certification);
  out.spheres = std::move(spheres);
  out.metrics = evaluate(*job.shape, out.spheres, linkSeed(options.seed ^ 0x9AE16A3B2F90404Full, job.link),
                         options.evaluation);
  out.metrics.certified_gap_bound = report.certified_gap_bound;
  out.metrics.certification_growth = report.growth;
  if (job.arm < 0) sweepFinger(model, out);
  out.metrics.fit_seconds = job.seconds + secondsSince(t0);
  return out;
}

}  // namespace

SphereSet fitRobot(const robot::RobotModel& model, const RobotFitOptions& options, const LinkProgress& progress) {
  const auto start = Clock::now();
  SphereSet result;
  result.source = "sphereguard fit";

  std::vector<LinkJob> jobs = linkJobs(model, options);
  std::vector<std::string> skipped;
  for (auto& job : jobs)
    if (!job.skip_reason.empty()) skipped.push_back(job.link + " (" + job.skip_reason + ")");
  std::ostringstream note;
  if (options.mirror) planMirroring(model, options, jobs, note);
  if (options.share_copies) findCopies(jobs);
  const std::vector<LinkJob*> fitted = prepareFitters(options, jobs);
  allocateCounts(options, fitted);

  // Final fits, certification and metrics, link by link; the mirrored links after the links
  // they mirror.
  std::vector<LinkSpheres> finished(jobs.size());
  std::vector<bool> done(jobs.size(), false);
  std::mutex report_mutex;
  auto finish = [&](LinkJob& job, std::vector<Sphere> spheres, const std::string& method) {
    const size_t index = static_cast<size_t>(&job - jobs.data());
    finished[index] = finishLink(model, options, job, std::move(spheres), method);
    done[index] = true;
    if (progress) {
      std::lock_guard<std::mutex> lock(report_mutex);
      progress(finished[index]);
    }
  };
  // A copy with its source's count takes the source's fit, moved; the certification and the
  // metrics are its own.
  std::vector<LinkJob*> originals, copies;
  for (auto* job : fitted)
    (job->copy_of >= 0 && jobs[static_cast<size_t>(job->copy_of)].count == job->count ? copies : originals).push_back(job);
  parallelFor(originals.size(), options.threads, [&](size_t i) {
    LinkJob& job = *originals[i];
    const LinkFit& fit = job.bestFitUpTo(job.count);
    finish(job, fit.spheres, fit.method);
  });
  parallelFor(copies.size(), options.threads, [&](size_t i) {
    LinkJob& job = *copies[i];
    LinkJob& source = jobs[static_cast<size_t>(job.copy_of)];
    const LinkFit& fit = source.bestFitUpTo(job.count);
    std::vector<Sphere> moved = fit.spheres;
    for (Sphere& sphere : moved) sphere.center = job.from_copied * sphere.center;
    finish(job, std::move(moved), fit.method + ", the same mesh as " + source.link);
  });
  std::vector<LinkJob*> mirrored;
  for (auto& job : jobs)
    if (job.mirror_of >= 0) mirrored.push_back(&job);
  parallelFor(mirrored.size(), options.threads, [&](size_t i) {
    LinkJob& job = *mirrored[i];
    const LinkSpheres& source = finished[static_cast<size_t>(job.mirror_of)];
    finish(job, mirrorSpheres(source.spheres, job.mirror_pair, job.mirror_plane), source.method + ", mirrored from " + source.link);
  });

  for (size_t i = 0; i < jobs.size(); ++i)
    if (done[i]) result.links.push_back(std::move(finished[i]));
  if (result.links.empty())
    throw Error(ErrorKind::Geometry, model.urdfPath().string(), "fit",
                "no link to fit has geometry" + (skipped.empty() ? std::string() : ": " + joinNames(skipped)));
  if (!skipped.empty()) note << "skipped (no geometry): " << joinNames(skipped) << ". ";
  result.note = note.str();
  result.total = totalMetrics(result.links);
  result.total.fit_seconds = secondsSince(start);
  return result;
}

SphereSet evaluateSphereSet(const robot::RobotModel& model, const SphereSet& set, robot::GeometryKind kind,
                            uint64_t seed, const EvaluationOptions& options, int threads) {
  SphereSet result;
  result.source = set.source;
  std::vector<std::string> order;
  std::map<std::string, LinkSpheres> bodies;
  std::vector<std::string> unknown;
  for (const auto& link : set.links) {
    if (model.findLink(link.link) == nullptr) {
      unknown.push_back(link.link);
      continue;
    }
    const auto [body, body_to_link] = model.movingAncestor(link.link);
    auto [it, inserted] = bodies.try_emplace(body);
    if (inserted) {
      order.push_back(body);
      it->second.link = body;
      it->second.method = link.method;
    }
    for (Sphere s : link.spheres) {
      s.center = body_to_link * s.center;
      it->second.spheres.push_back(s);
    }
  }
  std::vector<LinkSpheres> evaluated(order.size());
  std::vector<std::string> failed(order.size());
  parallelFor(order.size(), threads, [&](size_t i) {
    LinkSpheres out = bodies[order[i]];
    try {
      const geometry::MeshShape shape = linkShape(model, out.link, kind);
      out.solid = shape.solidKind();
      out.metrics = evaluate(shape, out.spheres, linkSeed(seed ^ 0x9AE16A3B2F90404Full, out.link), options);
    } catch (const Error& e) {
      failed[i] = e.what();
    }
    evaluated[i] = std::move(out);
  });
  std::ostringstream note;
  if (!set.note.empty()) note << set.note << ". ";  // what reading the set found (skipped placeholders)
  for (size_t i = 0; i < order.size(); ++i) {
    if (failed[i].empty())
      result.links.push_back(std::move(evaluated[i]));
    else
      note << "not evaluated: " << order[i] << " (" << failed[i] << "). ";
  }
  if (!unknown.empty()) note << "links not in the URDF: " << joinNames(unknown) << ". ";
  result.note = note.str();
  result.total = totalMetrics(result.links);
  return result;
}

}  // namespace sg::fit
