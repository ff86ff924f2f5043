// The narrow phase alone on a real trajectory: the poses of every body pair whose narrow phase ran
// at each step of a YADE run (written by benchmarks/peers/cubes_profile.py --dump, format in
// benchmarks/peers/poses.py) replayed through FeatureContactFinder exactly as the YADE Ig2 calls it
// (Ig2_SpheroPoly_Base::collide: the frame poseInFirst picks, one cache per pair, one
// workspace, the Ig2's default margins), with each caching stage on and off, in the same run.
//
//   bench_replay POSES [--reps=3] [--out=DIR]
//   bench_replay POSES --only=kept [--reps=N]   one mode, no check, no files (for a profiler)
//   --term-margin=F   the kept terms' margin, F (R1 + R2) (default the Ig2's, ContactTolerances::termMargin)
//   --frame=vertices  pose each pair in the frame of the body with more vertices, for comparison
//                     (default: poseInFirst, the Ig2's); the files get the suffix _frame-vertices
//
// Modes (each a peer of the others, interleaved rep by rep):
//   fresh     the reference: no kept terms, every call searches the candidate features and all
//             their pairs;
//   kept      the Ig2's defaults: kept terms (termMargin 0.1 (R1 + R2)); candidates kept only for
//             pairs of at least 64 features (a cube pair has 52: selected anew at each search);
//   cached    kept terms, and kept candidates (margin R1 + R2) for every pair.
// Every mode must give the reference's contacts: the checksum of every call's contacts (points,
// normals, depths, weights and keys, bit for bit) and the summed potential are compared, and
// the program exits with status 1 if they differ (a caching stage that changed a force).
//
// Reported per mode: time per step of the whole trajectory (median of --reps) and its speed-up
// over the reference, and, from one
// separately timed pass (a clock read per call), the calls that searched and those that replayed
// their kept terms, with their mean times; kept terms per replay. With the timed YADE run's
// InteractionLoop time (POSES.json) the narrow phase's (kept) share of the loop is printed (that run
// may have been on a differently loaded machine: read it as an estimate). The timed pass also
// splits the calls of the kept mode into eight classes: pairs of two bodies of one shape (cube and
// cube) or of two shapes (floor and cube), touching or apart (contacts found or not), searched or
// replayed; each with its calls per step, mean time and kept terms (classes.csv). Writes
// replay.csv and .json into --out (default benchmarks/kernel/results); a rerun replaces them.
#include <spheropoly/kernel/FeatureContacts.hpp>

#include "BenchCommon.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using spheropoly::CandidateCache;
using spheropoly::ContactSet;
using spheropoly::ContactTolerances;
using spheropoly::FeatureContact;
using spheropoly::FeatureContactFinder;
using spheropoly_bench::median;
using Poly = spheropoly::Polytope<double>;
using Vec  = Eigen::Vector3d;
using Mat  = Eigen::Matrix3d;

struct Pose {
	int a, b, shapeA, shapeB;
	Vec pos1, pos2;
	Mat rot1, rot2;
};

struct Trajectory {
	std::vector<Poly>              shapes;
	std::vector<std::vector<Pose>> steps;
	std::vector<std::vector<int>>  pair; // per step and pose: the pair's index (its cache)
	int                            pairs = 0;
};

template <class T> T get(std::ifstream& in)
{
	T x;
	in.read(reinterpret_cast<char*>(&x), sizeof x);
	if (!in) throw std::runtime_error("truncated pose file");
	return x;
}

Trajectory read(const std::string& path)
{
	std::ifstream in(path, std::ios::binary);
	if (!in) throw std::runtime_error("cannot open " + path);
	char magic[8];
	in.read(magic, 8);
	if (!in || std::memcmp(magic, "SPPOSES1", 8) != 0) throw std::runtime_error(path + " is not a pose file (benchmarks/peers/poses.py)");
	Trajectory t;
	const int  nShapes = get<std::int32_t>(in);
	for (int s = 0; s < nShapes; ++s) {
		const int                       nv = get<std::int32_t>(in), ne = get<std::int32_t>(in), nf = get<std::int32_t>(in);
		const double                    radius = get<double>(in);
		std::vector<Vec>                v(nv);
		std::vector<std::array<int, 2>> e(ne);
		std::vector<std::vector<int>>   f(nf);
		for (auto& x : v)
			for (int i = 0; i < 3; ++i)
				x[i] = get<double>(in);
		for (auto& x : e)
			for (int i = 0; i < 2; ++i)
				x[i] = get<std::int32_t>(in);
		for (auto& loop : f) {
			loop.resize(get<std::int32_t>(in));
			for (int& i : loop)
				i = get<std::int32_t>(in);
		}
		t.shapes.push_back(Poly::build(v, e, f, radius));
	}
	const int                          nSteps = get<std::int32_t>(in);
	std::map<std::pair<int, int>, int> index;
	for (int s = 0; s < nSteps; ++s) {
		const int n = get<std::int32_t>(in);
		t.steps.emplace_back(n);
		t.pair.emplace_back(n);
		for (int k = 0; k < n; ++k) {
			Pose& p  = t.steps.back()[k];
			p.a      = get<std::int32_t>(in);
			p.b      = get<std::int32_t>(in);
			p.shapeA = get<std::int32_t>(in);
			p.shapeB = get<std::int32_t>(in);
			if (p.shapeA < 0 || p.shapeA >= nShapes || p.shapeB < 0 || p.shapeB >= nShapes) throw std::runtime_error("shape index out of range");
			const auto readPose = [&](Vec& x, Mat& r) {
				for (int i = 0; i < 3; ++i)
					x[i] = get<double>(in);
				for (int i = 0; i < 9; ++i)
					r(i / 3, i % 3) = get<double>(in);
			};
			readPose(p.pos1, p.rot1);
			readPose(p.pos2, p.rot2);
			const auto it    = index.emplace(std::make_pair(p.a, p.b), int(index.size())).first;
			t.pair.back()[k] = it->second;
		}
	}
	t.pairs = int(index.size());
	return t;
}

struct Mode {
	const char* name;
	bool        keepTerms;
	bool        candidatesAlways;
};
const Mode modes[] = { { "fresh", false, false }, { "kept", true, false }, { "cached", true, true } };

struct Result {
	double        seconds   = 0; // of the whole trajectory
	double        potential = 0; // summed over every call
	std::uint64_t checksum  = 0; // of every call's contacts
	long          calls = 0, searches = 0, replays = 0, keptTerms = 0, evaluated = 0, contacts = 0;
	double        searchSeconds = 0, replaySeconds = 0; // timed pass only
	// Timed pass: per class (classOf), seconds, calls and kept terms after the call.
	double classSeconds[8] = {};
	long   classCalls[8] = {}, classTerms[8] = {};
};

// A call's class: 4 for two shapes (else one shape), + 2 touching (contacts found), + 1 searched.
int classOf(const Pose& p, bool touching, bool searched) { return (p.shapeA != p.shapeB ? 4 : 0) + (touching ? 2 : 0) + (searched ? 1 : 0); }

std::uint64_t mix(std::uint64_t h, std::uint64_t x)
{
	h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
	return h;
}
std::uint64_t bits(double x)
{
	std::uint64_t u;
	std::memcpy(&u, &x, sizeof u);
	return u;
}

// One pass over the trajectory in mode m; `timed`: a clock read around every call.
double termMargin      = ContactTolerances::termMargin; // --term-margin, a fraction of R1 + R2
bool   frameByVertices = false;                         // --frame=vertices

Result run(const Trajectory& t, const Mode& m, bool timed)
{
	using Clock = std::chrono::steady_clock;
	std::vector<CandidateCache<double>> caches(t.pairs);
	CandidateCache<double>              workspace;
	std::vector<FeatureContact<double>> out;
	Result                              r;
	const auto                          start = Clock::now();
	for (std::size_t s = 0; s < t.steps.size(); ++s)
		for (std::size_t k = 0; k < t.steps[s].size(); ++k) {
			const Pose& p = t.steps[s][k];
			const Poly& A = t.shapes[p.shapeA];
			const Poly& B = t.shapes[p.shapeB];
			// As Ig2_SpheroPoly_Base::collide: bounding spheres, then the frame poseInFirst picks.
			const double reach = A.radius + B.radius;
			if ((p.pos2 - p.pos1).norm() > A.boundingRadius + B.boundingRadius + reach) continue;
			const bool  swap = frameByVertices ? B.vertices.size() > A.vertices.size() : !spheropoly::poseInFirst(A, B);
			const Poly& P    = swap ? B : A;
			const Poly& Q    = swap ? A : B;
			const Mat&  RP   = swap ? p.rot2 : p.rot1;
			const Mat&  RQ   = swap ? p.rot1 : p.rot2;
			const Vec&  xP   = swap ? p.pos2 : p.pos1;
			const Vec&  xQ   = swap ? p.pos1 : p.pos2;
			auto&       cc   = caches[t.pair[s][k]];
			const bool  keep = m.candidatesAlways || A.featureCount() + B.featureCount() >= ContactTolerances::cacheMinFeatures;
			cc.margin        = ContactTolerances::candidateMargin * reach;
			if (cc.keepCandidates != keep) cc.valid = false;
			cc.keepCandidates = keep;
			cc.keepTerms      = m.keepTerms;
			cc.termMargin     = termMargin * reach;
			out.clear();
			const long                   refreshed = cc.termRefresh, rejected = cc.rejected, evaluations = cc.termEvaluations;
			const auto                   t0 = timed ? Clock::now() : start;
			FeatureContactFinder<double> finder(P, Q, RP.transpose() * RQ, RP.transpose() * (xQ - xP), ContactSet::Unique, &cc, &workspace);
			finder.blend(ContactTolerances::exclusionBlend).find(out);
			const bool searched = !m.keepTerms || cc.termRefresh != refreshed || cc.rejected != rejected;
			if (timed) {
				const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
				(searched ? r.searchSeconds : r.replaySeconds) += dt;
				const int c = classOf(p, !out.empty(), searched);
				r.classSeconds[c] += dt;
				r.classCalls[c] += 1;
				r.classTerms[c] += long(cc.terms.size());
			}
			++r.calls;
			++(searched ? r.searches : r.replays);
			if (!searched) {
				r.keptTerms += long(cc.terms.size());
				r.evaluated += cc.termEvaluations - evaluations;
			}
			r.potential += finder.potential();
			r.contacts += long(out.size());
			for (const auto& c : out) {
				r.checksum = mix(r.checksum, (std::uint64_t(t.pair[s][k]) << 32) ^ c.key.packed());
				for (const Vec* v : { &c.pointA, &c.pointB, &c.normal })
					for (int i = 0; i < 3; ++i)
						r.checksum = mix(r.checksum, bits((*v)[i]));
				r.checksum = mix(mix(r.checksum, bits(c.depth)), bits(c.weight));
			}
		}
	r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
	return r;
}

// The timed YADE run's InteractionLoop seconds per step, from POSES.json (0 if absent).
double loopSeconds(const std::string& path)
{
	std::ifstream     in(path + ".json");
	const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
	const auto        at = text.find("\"loopSecondsPerStep\":");
	return at == std::string::npos ? 0 : std::atof(text.c_str() + at + 21);
}

} // namespace

int main(int argc, char** argv)
{
	std::string path, outDir = "benchmarks/kernel/results";
	int         reps = 3;
	std::string only;
	for (int i = 1; i < argc; ++i) {
		const std::string a = argv[i];
		if (a.rfind("--reps=", 0) == 0) reps = std::atoi(a.c_str() + 7);
		else if (a.rfind("--only=", 0) == 0)
			only = a.substr(7);
		else if (a.rfind("--out=", 0) == 0)
			outDir = a.substr(6);
		else if (a.rfind("--term-margin=", 0) == 0) {
			char* end  = nullptr;
			termMargin = std::strtod(a.c_str() + 14, &end);
			if (*end || !(termMargin > 0 && std::isfinite(termMargin))) {
				std::fprintf(stderr, "bench_replay: --term-margin must be a number > 0 (got %s)\n", a.c_str() + 14);
				return 2;
			}
		} else if (a == "--frame=vertices" || a == "--frame=poseInFirst")
			frameByVertices = a == "--frame=vertices";
		else if (a.rfind("--", 0) == 0) {
			std::fprintf(
			        stderr,
			        "bench_replay: unknown option %s (known: --reps=N, --out=DIR, --only=MODE, --term-margin=F, --frame=vertices|poseInFirst)\n",
			        a.c_str());
			return 2;
		} else
			path = a;
	}
	if (path.empty() || reps < 1) {
		std::fprintf(stderr, "usage: bench_replay POSES [--reps=N >= 1] [--out=DIR]  (POSES from benchmarks/peers/cubes_profile.py --dump)\n");
		return 2;
	}
	Trajectory t;
	try {
		t = read(path);
	} catch (const std::exception& e) {
		std::fprintf(stderr, "bench_replay: %s\n", e.what());
		return 2;
	}
	const double steps = double(t.steps.size());
	std::printf("%s: %zu steps, %d pairs, %zu shapes\n", path.c_str(), t.steps.size(), t.pairs, t.shapes.size());
	const int nModes = int(sizeof modes / sizeof modes[0]);
	if (!only.empty()) {
		const Mode* m = std::find_if(modes, modes + nModes, [&](const Mode& x) { return only == x.name; });
		if (m == modes + nModes) {
			std::fprintf(stderr, "bench_replay: unknown mode %s (known: fresh, kept, cached)\n", only.c_str());
			return 2;
		}
		for (int rep = 0; rep < reps; ++rep)
			std::printf("%s: %.1f us/step\n", m->name, 1e6 * run(t, *m, false).seconds / steps);
		return 0;
	}
	std::vector<std::vector<double>> times(nModes);
	std::vector<Result>              first(nModes), timedPass(nModes);
	for (int rep = 0; rep < reps; ++rep)
		for (int m = 0; m < nModes; ++m) {
			const Result r = run(t, modes[m], false);
			times[m].push_back(r.seconds);
			if (rep == 0) first[m] = r;
		}
	for (int m = 0; m < nModes; ++m)
		timedPass[m] = run(t, modes[m], true);
	bool              same   = true;
	const double      loop   = loopSeconds(path);
	const std::string suffix = frameByVertices ? "_frame-vertices" : "";
	const std::string stem   = outDir + "/replay" + suffix;
	std::error_code   made;
	std::filesystem::create_directories(outDir, made);
	std::ofstream csv(stem + ".csv"), json(stem + ".json");
	if (!csv || !json) {
		std::fprintf(stderr, "bench_replay: cannot write %s.csv / .json (--out=%s)\n", stem.c_str(), outDir.c_str());
		return 2;
	}
	csv << "mode,steps,callsPerStep,usPerStep,speedUp,searchesPerStep,nsPerSearch,replaysPerStep,nsPerReplay,keptTermsPerReplay,evaluatedPerReplay,"
	       "contactsPerCall,potential,checksum,sameAsFresh\n";
	json << "{\"poses\": \"" << path << "\", \"termMargin\": " << termMargin << ", \"steps\": " << t.steps.size() << ", \"pairs\": " << t.pairs
	     << ", \"yadeLoopSecondsPerStep\": " << loop << ", \"rows\": [";
	const double fresh = median(times[0]), kept = median(times[1]);
	for (int m = 0; m < nModes; ++m) {
		const Result& r  = first[m];
		const Result& tp = timedPass[m];
		const bool    eq = r.checksum == first[0].checksum && r.potential == first[0].potential && tp.checksum == r.checksum;
		same             = same && eq;
		const double us  = 1e6 * median(times[m]) / steps;
		const double nsS = tp.searches ? 1e9 * tp.searchSeconds / double(tp.searches) : 0;
		const double nsR = tp.replays ? 1e9 * tp.replaySeconds / double(tp.replays) : 0;
		const double kpr = r.replays ? double(r.keptTerms) / double(r.replays) : 0;
		const double epr = r.replays ? double(r.evaluated) / double(r.replays) : 0;
		std::printf(
		        "%-7s %8.1f us/step (speed-up x%.2f), %.0f calls/step: %.0f searches (%.0f ns), %.0f replays (%.0f ns, %.1f kept terms, %.1f "
		        "evaluated), "
		        "%.2f contacts/call, potential %.17g %s\n",
		        modes[m].name,
		        us,
		        fresh / median(times[m]),
		        double(r.calls) / steps,
		        double(r.searches) / steps,
		        nsS,
		        double(r.replays) / steps,
		        nsR,
		        kpr,
		        epr,
		        double(r.contacts) / double(std::max(1L, r.calls)),
		        r.potential,
		        eq ? "same contacts" : "DIFFERENT CONTACTS from fresh");
		char line[512];
		std::snprintf(
		        line,
		        sizeof line,
		        "%s,%zu,%.1f,%.3f,%.4f,%.1f,%.1f,%.1f,%.1f,%.2f,%.2f,%.4f,%.17g,%016llx,%d\n",
		        modes[m].name,
		        t.steps.size(),
		        double(r.calls) / steps,
		        us,
		        fresh / median(times[m]),
		        double(r.searches) / steps,
		        nsS,
		        double(r.replays) / steps,
		        nsR,
		        kpr,
		        epr,
		        double(r.contacts) / double(std::max(1L, r.calls)),
		        r.potential,
		        static_cast<unsigned long long>(r.checksum),
		        int(eq));
		csv << line;
		std::snprintf(
		        line,
		        sizeof line,
		        "%s{\"mode\": \"%s\", \"usPerStep\": %.3f, \"speedUp\": %.4f, \"searchesPerStep\": %.1f, \"nsPerSearch\": %.1f, \"replaysPerStep\": "
		        "%.1f, "
		        "\"nsPerReplay\": %.1f, \"keptTermsPerReplay\": %.2f, \"evaluatedPerReplay\": %.2f, \"potential\": %.17g, \"sameAsFresh\": %s}",
		        m ? ", " : "",
		        modes[m].name,
		        us,
		        fresh / median(times[m]),
		        double(r.searches) / steps,
		        nsS,
		        double(r.replays) / steps,
		        nsR,
		        kpr,
		        epr,
		        r.potential,
		        eq ? "true" : "false");
		json << line;
	}
	json << "]}\n";
	std::ofstream classes(outDir + "/classes" + suffix + ".csv");
	classes << "mode,shapes,touching,searched,callsPerStep,nsPerCall,usPerStep,keptTerms\n";
	for (int m = 0; m < nModes; ++m)
		for (int c = 0; c < 8; ++c) {
			const Result& tp = timedPass[m];
			if (!tp.classCalls[c]) continue;
			const double perStep = double(tp.classCalls[c]) / steps, ns = 1e9 * tp.classSeconds[c] / double(tp.classCalls[c]);
			const double terms  = double(tp.classTerms[c]) / double(tp.classCalls[c]);
			const char*  shapes = c & 4 ? "two" : "one";
			char         line[256];
			std::snprintf(
			        line,
			        sizeof line,
			        "%s,%s,%d,%d,%.2f,%.1f,%.2f,%.2f\n",
			        modes[m].name,
			        shapes,
			        (c >> 1) & 1,
			        c & 1,
			        perStep,
			        ns,
			        perStep * ns / 1e3,
			        terms);
			classes << line;
			if (m == 1)
				std::printf(
				        "  kept, %s shape%s, %s, %s: %6.1f calls/step, %5.0f ns each (%5.1f us/step), %4.1f kept terms\n",
				        shapes,
				        c & 4 ? "s" : " ",
				        c & 2 ? "touching" : "apart   ",
				        c & 1 ? "searched" : "replayed",
				        perStep,
				        ns,
				        perStep * ns / 1e3,
				        terms);
		}
	if (loop > 0)
		std::printf(
		        "narrow phase (kept) %.1f us/step against %.1f us/step of YADE's InteractionLoop in the timed run (%.0f %%; the rest: the Ig2 and Law2 "
		        "around it and YADE's loop)\n",
		        1e6 * kept / steps,
		        1e6 * loop,
		        100 * kept / steps / loop);
	std::printf("wrote %s.csv, %s.json\n", stem.c_str(), stem.c_str());
	if (!same) {
		std::fprintf(stderr, "bench_replay: the caching stages changed the contacts\n");
		return 1;
	}
	return 0;
}
