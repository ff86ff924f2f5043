// Two-thread scaling of the narrow phase alone (issue 8, "OpenMP 1 against 2 threads"), then with
// each kind of data sharing that YADE's engine loop adds. No YADE: FeatureContactFinder on touching
// pairs, as the YADE Ig2 calls it (Ig2_SpheroPoly_Base::collide): each pair keeps its own CandidateCache with
// the kept terms on (termMargin = ContactTolerances::termMargin x (R1 + R2); a cube or tetrahedron
// pair has fewer than Ig2.cacheMinFeatures = 64 features, so its candidates are selected anew at
// each search: keepCandidates off), and each thread has one workspace for all its pairs.
//
// Scene: P pairs of equal rounded polytopes (cube of edge 1, or regular tetrahedron of edge 1;
// spheroradius 0.25), seeded random relative orientation and direction; B is placed along that
// direction so that the deepest feature contact is --depth x (R1 + R2) deep. Step t moves each
// pair's relative pose on a closed deterministic path (a function of t, not accumulated): B
// circles tangentially to the contact direction (radius 0.1 (R1 + R2)) and rocks about a random
// axis (amplitude 0.05 rad), period 256 steps, with a random phase per pair: the kept terms are
// replayed for some steps and searched anew when the motion exceeds their margin, as in a pile.
// Each step evaluates find() and potential() of every pair.
//
// T = 1 and T = 2 std::threads, each owning a contiguous slice of the pairs, meet at a barrier
// every step ("own"). Four variants locate what YADE's engine loop adds:
//  * "alternating" (2 threads): the slices swap threads at every step, so every pair's data (its
//    cache, its kept terms) moves from one core's cache to the other's at every step: the worst
//    case of a dynamic schedule such as the guided one of YADE's InteractionLoop, whose
//    interactions change threads from step to step;
//  * "bodies" (1 and 2 threads): the poses come from 2P body states, as in YADE: an integrator
//    phase (a contiguous slice of the bodies per thread, as NewtonIntegrator's static schedule)
//    writes each body's pose and velocity, a barrier, then each pair reads the states of its two
//    bodies (seeded random body ids, so half of them were written by the other core) and makes
//    the relative pose from them. The poses are those of "own" up to rounding;
//  * "forces" (1 and 2 threads): "bodies", and each pair adds its force and torque to its two
//    bodies in a force container made as YADE's (core/ForceContainerParallel.cpp: an array per
//    thread, but every addForce / addTorque also stores the container's shared `synced` flag and
//    its thread's entry of `_maxId`, one small vector for all threads, so both threads write the
//    same cache lines at every call); the integrator phase sums the threads' arrays of its bodies
//    and resets them (sync and ForceResetter);
//  * "forces-padded": the same with nothing shared written (no flag, each thread's maximum id on
//    a cache line of its own): the difference to "forces" is what those two stores cost.
// Repetitions are interleaved (1 own, 2 own, 2 alternating, 1 bodies, 2 bodies, 1 forces, 2 forces,
// 1 forces-padded, 2 forces-padded, 1 own, ...), each from fresh caches; step 0 (the first search
// of every pair) is not timed. Before each run, the round trip of a cache line between two threads
// (an atomic ping-pong) is measured. Reported: ns per pair-step (median over the quiet
// repetitions: those where every thread got at least 90 % of a core, CPU time over wall time; all
// are in the CSV), the speed-ups time(1 own) / time(2 own), time(1 own) / time(2 alternating) and
// time(1 X) / time(2 X) of the other variants, the ping-pong round trip, each thread's busy
// and CPU share. The summed potential over the run (pairs in order, each summed over its steps)
// must be bit-identical for every repetition and thread count (own and alternating: one value;
// the variants with bodies: another): the program exits with 1 if not.
//
//   bench_threads [--pairs=1000] [--steps=400] [--reps=5] [--scenes=cube,tetra] [--depth=0.03]
//                 [--out=benchmarks/kernel/results]
// writes OUT/threads.csv (one row per repetition) and OUT/threads.json (the date, the
// configuration, the rows and the summary; a rerun replaces them); plot with
// benchmarks/kernel/plot_threads.py.
#include <spheropoly/kernel/FeatureContacts.hpp>

#include "../../tests/kernel/tools/Shapes.hpp"
#include "BenchCommon.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace spheropoly;
using Poly = Polytope<double>;
using V    = Eigen::Vector3d;
using M    = Eigen::Matrix3d;

namespace {

using spheropoly_bench::median;
using spheropoly_bench::today;

constexpr double kPi              = 3.14159265358979323846;
constexpr int    kPeriod          = 256;   // steps of one closed path
constexpr double kCircle          = 0.1;   // tangential radius of the path, x (R1 + R2)
constexpr double kRock            = 0.05;  // rocking amplitude [rad]
constexpr int    kPingPongTrips   = 20000; // round trips of one ping-pong block, at most
constexpr double kPingPongSeconds = 0.01;  // and its time, at most
constexpr int    kPingPongBlocks  = 5;     // blocks per measurement (the median is kept)
constexpr double kQuiet           = 0.9;   // a run counts when each thread got at least this share of a core (CPU time / wall)

struct Options {
	int                      pairs = 1000, steps = 400, reps = 5;
	double                   depth = 0.03;
	std::vector<std::string> scenes { "cube", "tetra" };
	std::string              out = "benchmarks/kernel/results";
};

[[noreturn]] void usage(const std::string& why)
{
	std::fprintf(
	        stderr,
	        "bench_threads: %s\nusage: bench_threads [--pairs=N>=2] [--steps=N>=1] [--reps=N>=1] [--scenes=cube,tetra] "
	        "[--depth=0<D<1] [--out=DIR]\n",
	        why.c_str());
	std::exit(2);
}

int intArg(const std::string& name, const std::string& text, int minimum)
{
	char*      end = nullptr;
	const long v   = std::strtol(text.c_str(), &end, 10);
	if (text.empty() || *end != '\0' || v < minimum || v > 100000000)
		usage(name + " must be an integer >= " + std::to_string(minimum) + " (got '" + text + "')");
	return int(v);
}

Options parse(int argc, char** argv)
{
	Options o;
	for (int i = 1; i < argc; ++i) {
		const std::string a   = argv[i];
		const auto        eq  = a.find('=');
		const std::string key = a.substr(0, eq), val = eq == std::string::npos ? "" : a.substr(eq + 1);
		if (key == "--pairs") o.pairs = intArg(key, val, 2);
		else if (key == "--steps")
			o.steps = intArg(key, val, 1);
		else if (key == "--reps")
			o.reps = intArg(key, val, 1);
		else if (key == "--out" && !val.empty())
			o.out = val;
		else if (key == "--depth") {
			char* end = nullptr;
			o.depth   = std::strtod(val.c_str(), &end);
			if (val.empty() || *end != '\0' || !(o.depth > 0 && o.depth < 1)) usage("--depth must be in (0, 1) (got '" + val + "')");
		} else if (key == "--scenes") {
			o.scenes.clear();
			for (std::size_t p = 0; p <= val.size();) {
				const std::size_t q = std::min(val.find(',', p), val.size());
				const std::string s = val.substr(p, q - p);
				if (s != "cube" && s != "tetra") usage("--scenes: unknown scene '" + s + "' (known: cube, tetra)");
				o.scenes.push_back(s);
				p = q + 1;
			}
		} else
			usage("unknown argument '" + a + "'");
	}
	return o;
}

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double threadCpu()
{
	timespec ts {};
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
	return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Wait for the other threads; spins, then yields (2 shared cores: a descheduled peer must get its turn).
class SpinBarrier {
public:
	explicit SpinBarrier(int n)
	        : n_(n)
	{
	}
	void wait()
	{
		const unsigned g = generation_.load(std::memory_order_acquire);
		if (arrived_.fetch_add(1, std::memory_order_acq_rel) == n_ - 1) {
			arrived_.store(0, std::memory_order_relaxed);
			generation_.store(g + 1, std::memory_order_release);
			return;
		}
		for (int spins = 0; generation_.load(std::memory_order_acquire) == g;)
			if (++spins > 4096) std::this_thread::yield();
	}

private:
	const int n_;
	alignas(64) std::atomic<int> arrived_ { 0 };
	alignas(64) std::atomic<unsigned> generation_ { 0 };
};

// Median round trip [ns] of one cache line between two threads: one writes 1 and waits for 0,
// the other waits for 1 and writes 0 (-1: stop). Each block stops after kPingPongTrips round trips
// or kPingPongSeconds, whichever comes first (a descheduled peer makes a trip last a time slice).
double pingPongNs()
{
	std::vector<double> blocks;
	for (int b = 0; b < kPingPongBlocks; ++b) {
		alignas(64) std::atomic<int> flag { 0 };
		std::thread                  echo([&flag] {
                        flag.store(2, std::memory_order_release); // running
                        for (int f; (f = flag.load(std::memory_order_acquire)) != -1;)
                                if (f == 1) flag.store(0, std::memory_order_release);
                });
                while (flag.load(std::memory_order_acquire) != 2)
                        std::this_thread::yield(); // a new thread may first share this core
		const auto trip = [&flag] {
			flag.store(1, std::memory_order_release);
			while (flag.load(std::memory_order_acquire) != 0) { }
		};
		for (int i = 0; i < kPingPongTrips / 10; ++i)
			trip(); // warm-up, not timed
		const double t0    = now();
		int          trips = 0;
		double       t1    = t0;
		for (; trips < kPingPongTrips && t1 - t0 < kPingPongSeconds; ++trips, t1 = now())
			trip();
		flag.store(-1, std::memory_order_release);
		echo.join();
		blocks.push_back(1e9 * (t1 - t0) / trips);
	}
	std::sort(blocks.begin(), blocks.end());
	return blocks[blocks.size() / 2];
}

// A pair's relative pose at step 0 and its closed path (read only while timed).
struct Path {
	M      rot0;
	V      pos0, e1, e2, rockAxis;
	double phase = 0;
};

// One touching pair: its path, what it keeps between steps, what it summed; in the "bodies"
// variant, its two bodies.
struct alignas(64) Pair {
	Path                   path;
	int                    bodyA = 0, bodyB = 0;
	CandidateCache<double> cache;
	double                 potentialSum = 0;
	long                   contacts     = 0;
};

void configure(CandidateCache<double>& c, double reach)
{
	// As Ig2_SpheroPoly_Base::collide for a pair of fewer than cacheMinFeatures features.
	c.margin         = ContactTolerances::candidateMargin * reach;
	c.keepCandidates = false;
	c.keepTerms      = true;
	c.termMargin     = ContactTolerances::termMargin * reach;
}

// Pose of B in A's frame at step t.
void pose(const Path& p, int t, double reach, M& rot, V& pos)
{
	const double th  = 2 * kPi * t / kPeriod + p.phase;
	const double rho = kCircle * reach;
	pos              = p.pos0 + rho * (std::cos(th) - std::cos(p.phase)) * p.e1 + rho * (std::sin(th) - std::sin(p.phase)) * p.e2;
	rot              = Eigen::AngleAxisd(kRock * (std::sin(th) - std::sin(p.phase)), p.rockAxis).toRotationMatrix() * p.rot0;
}

M randomRotation(std::mt19937_64& g)
{
	std::uniform_real_distribution<double> u(0, 1);
	const double                           u1 = u(g), u2 = u(g), u3 = u(g), a = std::sqrt(1 - u1), b = std::sqrt(u1);
	return Eigen::Quaterniond(a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2), b * std::sin(2 * kPi * u3), b * std::cos(2 * kPi * u3))
	        .normalized()
	        .toRotationMatrix();
}

V randomUnit(std::mt19937_64& g)
{
	std::normal_distribution<double> n(0, 1);
	V                                v;
	do
		v = V(n(g), n(g), n(g));
	while (v.norm() < 1e-6);
	return v.normalized();
}

// Deepest contact of the paper set (every vertex-face and edge-edge pair: its deepest term is
// R1 + R2 - the cores' distance) of B at rot, pos.
double deepest(const Poly& A, const Poly& B, const M& rot, const V& pos)
{
	std::vector<FeatureContact<double>> out;
	FeatureContactFinder<double>(A, B, rot, pos, ContactSet::Paper).find(out);
	double d = 0;
	for (const auto& c : out)
		d = std::max(d, c.depth);
	return d;
}

std::vector<Pair> makePairs(const Poly& A, const Poly& B, int n, double depth, std::uint64_t seed)
{
	const double                           reach = A.radius + B.radius, target = depth * reach;
	std::mt19937_64                        g(seed);
	std::uniform_real_distribution<double> u(0, 1);
	std::vector<Pair>                      pairs(n);
	for (auto& pair : pairs) {
		Path& p     = pair.path;
		p.rot0      = randomRotation(g);
		const V dir = randomUnit(g);
		// Distance of the cores along dir grows with s (convex cores): bisect s for the depth.
		double lo = 0, hi = A.boundingRadius + B.boundingRadius + reach;
		for (int it = 0; it < 80; ++it) {
			const double mid                                      = 0.5 * (lo + hi);
			(deepest(A, B, p.rot0, mid * dir) > target ? lo : hi) = mid;
		}
		p.pos0     = hi * dir;
		p.e1       = dir.unitOrthogonal();
		p.e2       = dir.cross(p.e1);
		p.rockAxis = randomUnit(g);
		p.phase    = 2 * kPi * u(g);
		configure(pair.cache, reach);
	}
	// Bodies: a random permutation of 0..2n-1 gives each pair its two.
	std::vector<int> ids(2 * std::size_t(n));
	for (std::size_t i = 0; i < ids.size(); ++i)
		ids[i] = int(i);
	std::shuffle(ids.begin(), ids.end(), g);
	for (int i = 0; i < n; ++i) {
		pairs[i].bodyA = ids[2 * i];
		pairs[i].bodyB = ids[2 * i + 1];
	}
	return pairs;
}

// The "bodies" variant: a body's state, as a YADE State, written by the integrator phase and read
// by the pairs; and what the integrator knows of it (read only).
struct alignas(64) BodyState {
	M rot;
	V pos, vel, force = V::Zero(), torque = V::Zero();
};
struct BodyPath {
	int pair = -1; // the pair whose path moves this body (its body B), or -1: fixed at the anchor
	M   anchorRot; // world pose of the pair's body A
	V   anchorPos;
};

std::vector<BodyPath> makeBodyPaths(const std::vector<Pair>& pairs, std::uint64_t seed)
{
	std::mt19937_64                        g(seed);
	std::uniform_real_distribution<double> u(-10, 10);
	std::vector<BodyPath>                  bodies(2 * pairs.size());
	for (std::size_t i = 0; i < pairs.size(); ++i) {
		BodyPath anchor;
		anchor.anchorRot       = randomRotation(g);
		anchor.anchorPos       = V(u(g), u(g), u(g));
		bodies[pairs[i].bodyA] = anchor;
		anchor.pair            = int(i);
		bodies[pairs[i].bodyB] = anchor;
	}
	return bodies;
}

struct Rep {
	std::string scene;
	int         threads = 0, rep = 0;
	std::string variant; // own, alternating, bodies
	double      seconds = 0, nsPerPairStep = 0, potential = 0, contactsPerPairStep = 0, replaysPerSearch = 0;
	double      busyShareMin = 0, cpuShareMin = 0; // over the threads: work time / wall, thread CPU / wall
	double      pingPongNs = 0;                    // measured just before this repetition
};

// Per-thread force arrays as YADE's ForceContainer keeps them; `Shared`: with its shared stores.
template <bool Shared> class ForceArrays {
public:
	ForceArrays(int threads, int bodies)
	        : slots_(threads)
	        , maxId_(threads, 0)
	{
		for (Slot& s : slots_)
			s.force.assign(bodies, V::Zero()), s.torque.assign(bodies, V::Zero());
	}
	// Out of line, as YADE's (called from the Law2 of another translation unit): each call stores.
	__attribute__((noinline)) void addForce(int thread, int id, const V& f)
	{
		noteId(thread, id);
		slots_[thread].force[id] += f;
	}
	__attribute__((noinline)) void addTorque(int thread, int id, const V& t)
	{
		noteId(thread, id);
		slots_[thread].torque[id] += t;
	}
	// Sum of the threads' entries of body id, which are reset.
	V take(int id, V& torque)
	{
		V f    = V::Zero();
		torque = V::Zero();
		for (Slot& s : slots_) {
			f += s.force[id];
			torque += s.torque[id];
			s.force[id] = s.torque[id] = V::Zero();
		}
		synced_.store(true, std::memory_order_relaxed);
		return f;
	}

private:
	struct alignas(64) Slot {
		std::vector<V> force, torque;
		int            maxId = 0; // padded: the thread's maximum id on its own cache line
	};
	void noteId(int thread, int id)
	{
		if (Shared) {
			maxId_[thread] = std::max(maxId_[thread], id);   // YADE: _maxId[thread], the threads' entries side by side
			synced_.store(false, std::memory_order_relaxed); // YADE: synced = false (a plain bool; atomic here only to stay defined)
		} else
			slots_[thread].maxId = std::max(slots_[thread].maxId, id);
	}
	std::vector<Slot> slots_;
	std::vector<int>  maxId_;
	std::atomic<bool> synced_ { true };
};

enum class Variant { Own, Alternating, Bodies, Forces, ForcesPadded };
const char* name(Variant v)
{
	switch (v) {
		case Variant::Own: return "own";
		case Variant::Alternating: return "alternating";
		case Variant::Bodies: return "bodies";
		case Variant::Forces: return "forces";
		default: return "forces-padded";
	}
}

template <class Forces> void addPairForces(Forces& forces, int k, const Pair& p, const std::vector<FeatureContact<double>>& contacts)
{
	V f = V::Zero(), t = V::Zero();
	for (const auto& c : contacts) {
		const V fc = c.weight * c.depth * c.normal;
		f += fc;
		t += c.pointB.cross(fc);
	}
	forces.addForce(k, p.bodyA, -f);
	forces.addForce(k, p.bodyB, f);
	forces.addTorque(k, p.bodyA, -t);
	forces.addTorque(k, p.bodyB, t);
}

// One repetition from `start` (the pairs with fresh caches): steps 0..steps (step 0 not timed), T threads.
Rep run(const Poly& A, const Poly& B, const Options& o, const std::vector<Pair>& start, const std::vector<BodyPath>& bodyPaths, int T, Variant variant)
{
	std::vector<Pair>      pairs = start;
	std::vector<BodyState> states(bodyPaths.size());
	std::vector<Path>      paths; // what the integrator reads: apart from the pairs' data
	for (const Pair& p : start)
		paths.push_back(p.path);
	const bool          alternate = variant == Variant::Alternating, withBodies = variant >= Variant::Bodies;
	ForceArrays<true>   shared(T, int(states.size()));
	ForceArrays<false>  padded(T, int(states.size()));
	const double        reach = A.radius + B.radius;
	SpinBarrier         barrier(T);
	std::vector<double> busy(T, 0), cpu(T, 0);
	double              t0 = 0, t1 = 0;
	const auto          work = [&](int k) {
                CandidateCache<double>              workspace; // one per thread, hot from pair to pair
                std::vector<FeatureContact<double>> out;
                M                                   rot;
                V                                   pos;
                double                              busySum = 0, cpu0 = 0;
                for (int t = 0; t <= o.steps; ++t) {
                        barrier.wait();
                        if (t == 1) {
                                if (k == 0) t0 = now();
                                cpu0 = threadCpu();
                        }
                        double w0 = now();
                        if (withBodies) { // the integrator: this thread's slice of the bodies
                                const int nb = int(states.size()), b0 = int(long(nb) * k / T), b1 = int(long(nb) * (k + 1) / T);
                                for (int j = b0; j < b1; ++j) {
                                        const BodyPath& bp     = bodyPaths[j];
                                        BodyState&      st     = states[j];
                                        const V         before = st.pos;
                                        if (bp.pair < 0) {
                                                st.rot = bp.anchorRot;
                                                st.pos = bp.anchorPos;
                                        } else {
                                                pose(paths[bp.pair], t, reach, rot, pos);
                                                st.rot = bp.anchorRot * rot;
                                                st.pos = bp.anchorPos + bp.anchorRot * pos;
                                        }
                                        st.vel = st.pos - before;
                                        if (variant == Variant::Forces) st.force = shared.take(j, st.torque);
                                        if (variant == Variant::ForcesPadded) st.force = padded.take(j, st.torque);
                                }
                                if (t >= 1) busySum += now() - w0;
                                barrier.wait();
                                w0 = now();
                        }
                        const int slice = alternate ? (k + t) % T : k;
                        const int begin = int(long(o.pairs) * slice / T), end = int(long(o.pairs) * (slice + 1) / T);
                        for (int i = begin; i < end; ++i) {
                                Pair& p = pairs[i];
                                if (withBodies) {
                                        const BodyState &sa = states[p.bodyA], &sb = states[p.bodyB];
                                        rot = sa.rot.transpose() * sb.rot;
                                        pos = sa.rot.transpose() * (sb.pos - sa.pos);
                                } else
                                        pose(p.path, t, reach, rot, pos);
                                out.clear();
                                FeatureContactFinder<double> finder(A, B, rot, pos, ContactSet::Unique, &p.cache, &workspace);
                                p.contacts += finder.find(out);
                                p.potentialSum += finder.potential();
                                if (variant == Variant::Forces) addPairForces(shared, k, p, out);
                                if (variant == Variant::ForcesPadded) addPairForces(padded, k, p, out);
                        }
                        if (t >= 1) busySum += now() - w0;
                }
                barrier.wait();
                if (k == 0) t1 = now();
                busy[k] = busySum;
                cpu[k]  = threadCpu() - cpu0;
	};
	std::vector<std::thread> team;
	for (int k = 0; k < T; ++k)
		team.emplace_back(work, k);
	for (auto& th : team)
		th.join();

	Rep r;
	r.threads       = T;
	r.variant       = name(variant);
	r.seconds       = t1 - t0;
	r.nsPerPairStep = 1e9 * r.seconds / (double(o.pairs) * o.steps);
	long contacts = 0, refresh = 0, reuse = 0;
	for (const auto& p : pairs) {
		r.potential += p.potentialSum;
		contacts += p.contacts;
		refresh += p.cache.termRefresh;
		reuse += p.cache.termReuse;
	}
	r.contactsPerPairStep = double(contacts) / (double(o.pairs) * (o.steps + 1));
	r.replaysPerSearch    = refresh > 0 ? double(reuse) / double(refresh) : 0;
	r.busyShareMin        = *std::min_element(busy.begin(), busy.end()) / r.seconds;
	r.cpuShareMin         = *std::min_element(cpu.begin(), cpu.end()) / r.seconds;
	return r;
}

} // namespace

int main(int argc, char** argv)
{
	const Options     o    = parse(argc, argv);
	const std::string stem = o.out + "/threads";
	// The runs of one round, in order: threads and variant.
	const std::pair<int, Variant> runs[]
	        = { { 1, Variant::Own },    { 2, Variant::Own },    { 2, Variant::Alternating },  { 1, Variant::Bodies },      { 2, Variant::Bodies },
		    { 1, Variant::Forces }, { 2, Variant::Forces }, { 1, Variant::ForcesPadded }, { 2, Variant::ForcesPadded } };
	constexpr int    kRuns = 9;
	std::vector<Rep> rows;
	struct Summary {
		std::string scene;
		double      ns[kRuns];      // median ns per pair-step of each run of the round, over its quiet repetitions
		int         counted[kRuns]; // how many repetitions were quiet (cpuShareMin >= kQuiet)
		double      speedup, speedupAlternating, speedupBodies, speedupForces, speedupForcesPadded, pingPong;
		double      potentialOwn, potentialBodies;
		bool        identical;
	};
	std::vector<Summary> summary;
	bool                 allIdentical = true;
	for (const std::string& scene : o.scenes) {
		const Poly                  A         = scene == "cube" ? spheropoly_test::box(1, 1, 1, 0.25) : spheropoly_test::tetra(1, 0.25);
		const Poly                  B         = scene == "cube" ? spheropoly_test::box(1, 1, 1, 0.25) : spheropoly_test::tetra(1, 0.25);
		const std::uint64_t         seed      = scene == "cube" ? 20091 : 20092;
		const std::vector<Pair>     start     = makePairs(A, B, o.pairs, o.depth, seed);
		const std::vector<BodyPath> bodyPaths = makeBodyPaths(start, seed + 1);
		std::vector<double>         ns[kRuns], all[kRuns], pp;
		for (int rep = 0; rep < o.reps; ++rep)
			for (int m = 0; m < kRuns; ++m) {
				const double ping = pingPongNs();
				Rep          r    = run(A, B, o, start, bodyPaths, runs[m].first, runs[m].second);
				r.scene           = scene;
				r.rep             = rep;
				r.pingPongNs      = ping;
				pp.push_back(ping);
				all[m].push_back(r.nsPerPairStep);
				if (r.cpuShareMin >= kQuiet) ns[m].push_back(r.nsPerPairStep);
				rows.push_back(r);
				std::printf(
				        "%-5s T=%d %-11s rep %d: %8.1f ns/pair-step, %.3f contacts/pair-step, %.1f replays/search, busy >= %.2f, CPU >= %.2f, "
				        "ping-pong %.0f ns, potential %a\n",
				        scene.c_str(),
				        r.threads,
				        r.variant.c_str(),
				        rep,
				        r.nsPerPairStep,
				        r.contactsPerPairStep,
				        r.replaysPerSearch,
				        r.busyShareMin,
				        r.cpuShareMin,
				        ping,
				        r.potential);
				std::fflush(stdout);
			}
		Summary s {};
		s.scene = scene;
		for (int m = 0; m < kRuns; ++m) {
			s.counted[m] = int(ns[m].size());
			s.ns[m]      = median(ns[m].empty() ? all[m] : ns[m]); // no quiet run: all of them (counted 0 says so)
		}
		s.speedup             = s.ns[0] / s.ns[1];
		s.speedupAlternating  = s.ns[0] / s.ns[2];
		s.speedupBodies       = s.ns[3] / s.ns[4];
		s.speedupForces       = s.ns[5] / s.ns[6];
		s.speedupForcesPadded = s.ns[7] / s.ns[8];
		s.pingPong            = median(pp);
		s.identical           = true;
		bool firstOwn = true, firstBodies = true;
		for (const Rep& r : rows) {
			if (r.scene != scene) continue;
			const bool bodies = r.variant != "own" && r.variant != "alternating";
			double&    ref    = bodies ? s.potentialBodies : s.potentialOwn;
			bool&      first  = bodies ? firstBodies : firstOwn;
			if (first) ref = r.potential;
			first       = false;
			s.identical = s.identical && std::memcmp(&r.potential, &ref, sizeof(double)) == 0;
		}
		allIdentical = allIdentical && s.identical;
		std::printf(
		        "%-5s: median ns/pair-step (1 thread, 2 threads, speed-up): own %.1f %.1f x%.3f, alternating %.1f x%.3f; bodies %.1f %.1f x%.3f; "
		        "forces %.1f %.1f x%.3f; forces-padded %.1f %.1f x%.3f; ping-pong round trip %.0f ns; summed potential %s (own %.17g, bodies %.17g)\n",
		        scene.c_str(),
		        s.ns[0],
		        s.ns[1],
		        s.speedup,
		        s.ns[2],
		        s.speedupAlternating,
		        s.ns[3],
		        s.ns[4],
		        s.speedupBodies,
		        s.ns[5],
		        s.ns[6],
		        s.speedupForces,
		        s.ns[7],
		        s.ns[8],
		        s.speedupForcesPadded,
		        s.pingPong,
		        s.identical ? "bit-identical" : "DIFFERS",
		        s.potentialOwn,
		        s.potentialBodies);
		std::printf("%-5s: quiet repetitions counted per run:", scene.c_str());
		for (int m = 0; m < kRuns; ++m)
			std::printf(" %d %s %d/%d;", runs[m].first, name(runs[m].second), s.counted[m], o.reps);
		std::printf("\n");
		summary.push_back(s);
	}

	FILE* csv  = std::fopen((stem + ".csv").c_str(), "w");
	FILE* json = std::fopen((stem + ".json").c_str(), "w");
	if (!csv || !json) {
		std::fprintf(stderr, "bench_threads: cannot write %s.csv/.json (does --out=%s exist?)\n", stem.c_str(), o.out.c_str());
		return 2;
	}
	std::fprintf(
	        csv, "scene,threads,variant,rep,seconds,nsPerPairStep,contactsPerPairStep,replaysPerSearch,busyShareMin,cpuShareMin,pingPongNs,potential\n");
	for (const Rep& r : rows)
		std::fprintf(
		        csv,
		        "%s,%d,%s,%d,%.6g,%.6g,%.6g,%.6g,%.4f,%.4f,%.6g,%.17g\n",
		        r.scene.c_str(),
		        r.threads,
		        r.variant.c_str(),
		        r.rep,
		        r.seconds,
		        r.nsPerPairStep,
		        r.contactsPerPairStep,
		        r.replaysPerSearch,
		        r.busyShareMin,
		        r.cpuShareMin,
		        r.pingPongNs,
		        r.potential);
	std::fclose(csv);
	std::fprintf(
	        json,
	        "{\n \"date\": \"%s\",\n \"pairs\": %d,\n \"steps\": %d,\n \"reps\": %d,\n \"depth\": %g,\n \"period\": %d,\n \"circle\": %g,\n"
	        " \"rock\": %g,\n \"termMargin\": %g,\n \"quietShare\": %g,\n \"hardwareThreads\": %u,\n \"summary\": [\n",
	        today().c_str(),
	        o.pairs,
	        o.steps,
	        o.reps,
	        o.depth,
	        kPeriod,
	        kCircle,
	        kRock,
	        ContactTolerances::termMargin,
	        kQuiet,
	        std::thread::hardware_concurrency());
	for (std::size_t i = 0; i < summary.size(); ++i) {
		const Summary& s = summary[i];
		std::fprintf(
		        json,
		        "  {\"scene\": \"%s\", \"nsOwn1\": %.6g, \"nsOwn2\": %.6g, \"nsAlternating2\": %.6g, \"nsBodies1\": %.6g, \"nsBodies2\": %.6g, "
		        "\"nsForces1\": %.6g, \"nsForces2\": %.6g, \"nsForcesPadded1\": %.6g, \"nsForcesPadded2\": %.6g, "
		        "\"speedup\": %.6g, \"speedupAlternating\": %.6g, \"speedupBodies\": %.6g, \"speedupForces\": %.6g, \"speedupForcesPadded\": %.6g, "
		        "\"pingPongNs\": %.6g, \"potentialOwn\": %.17g, \"potentialBodies\": %.17g, \"bitIdentical\": %s, \"quietCounted\": [%d, %d, %d, %d, "
		        "%d, %d, %d, %d, %d]}%s\n",
		        s.scene.c_str(),
		        s.ns[0],
		        s.ns[1],
		        s.ns[2],
		        s.ns[3],
		        s.ns[4],
		        s.ns[5],
		        s.ns[6],
		        s.ns[7],
		        s.ns[8],
		        s.speedup,
		        s.speedupAlternating,
		        s.speedupBodies,
		        s.speedupForces,
		        s.speedupForcesPadded,
		        s.pingPong,
		        s.potentialOwn,
		        s.potentialBodies,
		        s.identical ? "true" : "false",
		        s.counted[0],
		        s.counted[1],
		        s.counted[2],
		        s.counted[3],
		        s.counted[4],
		        s.counted[5],
		        s.counted[6],
		        s.counted[7],
		        s.counted[8],
		        i + 1 < summary.size() ? "," : "");
	}
	std::fprintf(json, " ],\n \"rows\": [\n");
	for (std::size_t i = 0; i < rows.size(); ++i) {
		const Rep& r = rows[i];
		std::fprintf(
		        json,
		        "  {\"scene\": \"%s\", \"threads\": %d, \"variant\": \"%s\", \"rep\": %d, \"seconds\": %.6g, \"nsPerPairStep\": %.6g, "
		        "\"contactsPerPairStep\": %.6g, \"replaysPerSearch\": %.6g, \"busyShareMin\": %.4f, \"cpuShareMin\": %.4f, \"pingPongNs\": %.6g, "
		        "\"potential\": %.17g}%s\n",
		        r.scene.c_str(),
		        r.threads,
		        r.variant.c_str(),
		        r.rep,
		        r.seconds,
		        r.nsPerPairStep,
		        r.contactsPerPairStep,
		        r.replaysPerSearch,
		        r.busyShareMin,
		        r.cpuShareMin,
		        r.pingPongNs,
		        r.potential,
		        i + 1 < rows.size() ? "," : "");
	}
	std::fprintf(json, " ]\n}\n");
	std::fclose(json);
	std::printf("wrote %s.csv %s.json\n", stem.c_str(), stem.c_str());
	if (!allIdentical) {
		std::fprintf(stderr, "bench_threads: the summed potential differs between repetitions or thread counts\n");
		return 1;
	}
	return 0;
}
