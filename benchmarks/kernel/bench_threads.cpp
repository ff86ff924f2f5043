// Two-thread scaling of the narrow phase alone (issue 8, "OpenMP 1 against 2 threads"): no YADE,
// no body states shared between threads, only FeatureContactFinder on touching pairs, as the
// YADE Ig2 calls it (Ig2_SpheroPoly_Base::collide): each pair keeps its own CandidateCache with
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
// every step. A third run on 2 threads swaps the slices between the threads at every step
// ("alternating"): every pair's data (its cache, its kept terms) then moves from one core's cache
// to the other's at every step, the worst case of a dynamic schedule such as the guided one of
// YADE's InteractionLoop, whose interactions change threads from step to step. Repetitions are
// interleaved (1, 2, 2 alternating, 1, ...), each from fresh caches; step 0 (the first search of
// every pair) is not timed. Between repetitions, the round trip of a cache line
// between two threads (an atomic ping-pong) is measured. Reported: ns per pair-step (median over
// the repetitions), the speed-ups time(1) / time(2) and time(1) / time(2, alternating), the ping-pong round trip, each thread's busy
// and CPU share. The summed potential over the run (pairs in order, each summed over its steps)
// must be bit-identical for every repetition and thread count: the program exits with 1 if not.
//
//   bench_threads [--pairs=1000] [--steps=400] [--reps=5] [--scenes=cube,tetra] [--depth=0.03]
//                 [--out=benchmarks/kernel/results]
// writes OUT/threads_<date>.csv (one row per repetition) and OUT/threads_<date>.json (the
// configuration, the rows and the summary); plot with benchmarks/kernel/plot_threads.py.
#include <spheropoly/kernel/FeatureContacts.hpp>

#include "../../tests/kernel/tools/Shapes.hpp"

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
using V = Eigen::Vector3d;
using M = Eigen::Matrix3d;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPeriod = 256;          // steps of one closed path
constexpr double kCircle = 0.1;       // tangential radius of the path, x (R1 + R2)
constexpr double kRock = 0.05;        // rocking amplitude [rad]
constexpr int kPingPongTrips = 20000; // round trips of one ping-pong block
constexpr int kPingPongBlocks = 5;    // blocks per measurement (the median is kept)

struct Options {
    int pairs = 1000, steps = 400, reps = 5;
    double depth = 0.03;
    std::vector<std::string> scenes{"cube", "tetra"};
    std::string out = "benchmarks/kernel/results";
};

[[noreturn]] void usage(const std::string& why) {
    std::fprintf(stderr, "bench_threads: %s\nusage: bench_threads [--pairs=N>=2] [--steps=N>=1] [--reps=N>=1] [--scenes=cube,tetra] "
                         "[--depth=0<D<1] [--out=DIR]\n", why.c_str());
    std::exit(2);
}

int intArg(const std::string& name, const std::string& text, int minimum) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || v < minimum || v > 100000000) usage(name + " must be an integer >= " + std::to_string(minimum) + " (got '" + text + "')");
    return int(v);
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto eq = a.find('=');
        const std::string key = a.substr(0, eq), val = eq == std::string::npos ? "" : a.substr(eq + 1);
        if (key == "--pairs") o.pairs = intArg(key, val, 2);
        else if (key == "--steps") o.steps = intArg(key, val, 1);
        else if (key == "--reps") o.reps = intArg(key, val, 1);
        else if (key == "--out" && !val.empty()) o.out = val;
        else if (key == "--depth") {
            char* end = nullptr;
            o.depth = std::strtod(val.c_str(), &end);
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

double threadCpu() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Wait for the other threads; spins, then yields (2 shared cores: a descheduled peer must get its turn).
class SpinBarrier {
public:
    explicit SpinBarrier(int n) : n_(n) {}
    void wait() {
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
    alignas(64) std::atomic<int> arrived_{0};
    alignas(64) std::atomic<unsigned> generation_{0};
};

// Median round trip [ns] of one cache line between two threads: one writes 1 and waits for 0,
// the other waits for 1 and writes 0.
double pingPongNs() {
    std::vector<double> blocks;
    for (int b = 0; b < kPingPongBlocks; ++b) {
        alignas(64) std::atomic<int> flag{0};
        std::thread echo([&flag] {
            for (int i = 0; i < kPingPongTrips; ++i) {
                while (flag.load(std::memory_order_acquire) != 1) {
                }
                flag.store(0, std::memory_order_release);
            }
        });
        const double t0 = now();
        for (int i = 0; i < kPingPongTrips; ++i) {
            flag.store(1, std::memory_order_release);
            while (flag.load(std::memory_order_acquire) != 0) {
            }
        }
        blocks.push_back(1e9 * (now() - t0) / kPingPongTrips);
        echo.join();
    }
    std::sort(blocks.begin(), blocks.end());
    return blocks[blocks.size() / 2];
}

// One touching pair: its pose at step 0 and path, what it keeps between steps, what it summed.
struct alignas(64) Pair {
    M rot0;
    V pos0, e1, e2, rockAxis;
    double phase = 0;
    CandidateCache<double> cache;
    double potentialSum = 0;
    long contacts = 0;
};

void configure(CandidateCache<double>& c, double reach) {
    // As Ig2_SpheroPoly_Base::collide for a pair of fewer than cacheMinFeatures features.
    c.margin = reach;
    c.keepCandidates = false;
    c.keepTerms = true;
    c.termMargin = ContactTolerances::termMargin * reach;
}

// Pose of B in A's frame at step t.
void pose(const Pair& p, int t, double reach, M& rot, V& pos) {
    const double th = 2 * kPi * t / kPeriod + p.phase;
    const double rho = kCircle * reach;
    pos = p.pos0 + rho * (std::cos(th) - std::cos(p.phase)) * p.e1 + rho * (std::sin(th) - std::sin(p.phase)) * p.e2;
    rot = Eigen::AngleAxisd(kRock * (std::sin(th) - std::sin(p.phase)), p.rockAxis).toRotationMatrix() * p.rot0;
}

M randomRotation(std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(0, 1);
    const double u1 = u(g), u2 = u(g), u3 = u(g), a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return Eigen::Quaterniond(a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2), b * std::sin(2 * kPi * u3), b * std::cos(2 * kPi * u3))
            .normalized()
            .toRotationMatrix();
}

V randomUnit(std::mt19937_64& g) {
    std::normal_distribution<double> n(0, 1);
    V v;
    do v = V(n(g), n(g), n(g));
    while (v.norm() < 1e-6);
    return v.normalized();
}

// Deepest contact of the paper set (every vertex-face and edge-edge pair: its deepest term is
// R1 + R2 - the cores' distance) of B at rot, pos.
double deepest(const Poly& A, const Poly& B, const M& rot, const V& pos) {
    std::vector<FeatureContact<double>> out;
    FeatureContactFinder<double>(A, B, rot, pos, ContactSet::Paper).find(out);
    double d = 0;
    for (const auto& c : out) d = std::max(d, c.depth);
    return d;
}

std::vector<Pair> makePairs(const Poly& A, const Poly& B, int n, double depth, std::uint64_t seed) {
    const double reach = A.radius + B.radius, target = depth * reach;
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Pair> pairs(n);
    for (auto& p : pairs) {
        p.rot0 = randomRotation(g);
        const V dir = randomUnit(g);
        // Distance of the cores along dir grows with s (convex cores): bisect s for the depth.
        double lo = 0, hi = A.boundingRadius + B.boundingRadius + reach;
        for (int it = 0; it < 80; ++it) {
            const double mid = 0.5 * (lo + hi);
            (deepest(A, B, p.rot0, mid * dir) > target ? lo : hi) = mid;
        }
        p.pos0 = hi * dir;
        p.e1 = dir.unitOrthogonal();
        p.e2 = dir.cross(p.e1);
        p.rockAxis = randomUnit(g);
        p.phase = 2 * kPi * u(g);
        configure(p.cache, reach);
    }
    return pairs;
}

struct Rep {
    std::string scene;
    int threads = 0, rep = 0;
    bool alternate = false; // the slices swapped threads at every step
    double seconds = 0, nsPerPairStep = 0, potential = 0, contactsPerPairStep = 0, replaysPerSearch = 0;
    double busyShareMin = 0, cpuShareMin = 0; // over the threads: work time / wall, thread CPU / wall
    double pingPongNs = 0;                    // measured just before this repetition
};

// One repetition from `start` (the pairs with fresh caches): steps 0..steps (step 0 not timed), T threads.
Rep run(const Poly& A, const Poly& B, const Options& o, const std::vector<Pair>& start, int T, bool alternate) {
    std::vector<Pair> pairs = start;
    const double reach = A.radius + B.radius;
    SpinBarrier barrier(T);
    std::vector<double> busy(T, 0), cpu(T, 0);
    double t0 = 0, t1 = 0;
    const auto work = [&](int k) {
        CandidateCache<double> workspace; // one per thread, hot from pair to pair
        std::vector<FeatureContact<double>> out;
        M rot;
        V pos;
        double busySum = 0, cpu0 = 0;
        for (int t = 0; t <= o.steps; ++t) {
            barrier.wait();
            if (t == 1) {
                if (k == 0) t0 = now();
                cpu0 = threadCpu();
            }
            const int slice = alternate ? (k + t) % T : k;
            const int begin = int(long(o.pairs) * slice / T), end = int(long(o.pairs) * (slice + 1) / T);
            const double w0 = now();
            for (int i = begin; i < end; ++i) {
                Pair& p = pairs[i];
                pose(p, t, reach, rot, pos);
                out.clear();
                FeatureContactFinder<double> finder(A, B, rot, pos, ContactSet::Unique, &p.cache, &workspace);
                p.contacts += finder.find(out);
                p.potentialSum += finder.potential();
            }
            if (t >= 1) busySum += now() - w0;
        }
        barrier.wait();
        if (k == 0) t1 = now();
        busy[k] = busySum;
        cpu[k] = threadCpu() - cpu0;
    };
    std::vector<std::thread> team;
    for (int k = 0; k < T; ++k) team.emplace_back(work, k);
    for (auto& th : team) th.join();

    Rep r;
    r.threads = T;
    r.alternate = alternate;
    r.seconds = t1 - t0;
    r.nsPerPairStep = 1e9 * r.seconds / (double(o.pairs) * o.steps);
    long contacts = 0, refresh = 0, reuse = 0;
    for (const auto& p : pairs) {
        r.potential += p.potentialSum;
        contacts += p.contacts;
        refresh += p.cache.termRefresh;
        reuse += p.cache.termReuse;
    }
    r.contactsPerPairStep = double(contacts) / (double(o.pairs) * (o.steps + 1));
    r.replaysPerSearch = refresh > 0 ? double(reuse) / double(refresh) : 0;
    r.busyShareMin = *std::min_element(busy.begin(), busy.end()) / r.seconds;
    r.cpuShareMin = *std::min_element(cpu.begin(), cpu.end()) / r.seconds;
    return r;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string today() {
    char buf[32];
    const std::time_t t = std::time(nullptr);
    std::strftime(buf, sizeof buf, "%Y-%m-%d", std::gmtime(&t));
    return buf;
}

} // namespace

int main(int argc, char** argv) {
    const Options o = parse(argc, argv);
    const std::string stem = o.out + "/threads_" + today();
    std::vector<Rep> rows;
    struct Summary {
        std::string scene;
        double ns1, ns2, ns2alt, speedup, speedupAlt, pingPong;
        bool identical;
        double potential;
    };
    std::vector<Summary> summary;
    bool allIdentical = true;
    for (const std::string& scene : o.scenes) {
        const Poly A = scene == "cube" ? spheropoly_test::box(1, 1, 1, 0.25) : spheropoly_test::tetra(1, 0.25);
        const Poly B = scene == "cube" ? spheropoly_test::box(1, 1, 1, 0.25) : spheropoly_test::tetra(1, 0.25);
        const std::vector<Pair> start = makePairs(A, B, o.pairs, o.depth, scene == "cube" ? 20091 : 20092);
        std::vector<double> ns[3], pp;
        for (int rep = 0; rep < o.reps; ++rep)
            for (int mode = 0; mode < 3; ++mode) {
                const int T = mode == 0 ? 1 : 2;
                const double ping = pingPongNs();
                Rep r = run(A, B, o, start, T, mode == 2);
                r.scene = scene;
                r.rep = rep;
                r.pingPongNs = ping;
                pp.push_back(ping);
                ns[mode].push_back(r.nsPerPairStep);
                rows.push_back(r);
                std::printf("%-5s T=%d%s rep %d: %8.1f ns/pair-step, %.3f contacts/pair-step, %.1f replays/search, busy >= %.2f, CPU >= %.2f, "
                            "ping-pong %.0f ns, potential %a\n",
                            scene.c_str(), T, r.alternate ? " alternating" : "", rep, r.nsPerPairStep, r.contactsPerPairStep, r.replaysPerSearch, r.busyShareMin, r.cpuShareMin, ping,
                            r.potential);
                std::fflush(stdout);
            }
        Summary s{scene, median(ns[0]), median(ns[1]), median(ns[2]), 0, 0, median(pp), true, 0};
        s.speedup = s.ns1 / s.ns2;
        s.speedupAlt = s.ns1 / s.ns2alt;
        for (const Rep& r : rows)
            if (r.scene == scene) {
                if (r.threads == 1 && r.rep == 0) s.potential = r.potential;
                s.identical = s.identical && std::memcmp(&r.potential, &s.potential, sizeof(double)) == 0;
            }
        allIdentical = allIdentical && s.identical;
        std::printf("%-5s: median %.1f ns/pair-step on 1 thread, %.1f on 2: speed-up x%.3f; slices alternating %.1f: x%.3f; "
                    "ping-pong round trip %.0f ns; summed potential %s (%.17g)\n",
                    scene.c_str(), s.ns1, s.ns2, s.speedup, s.ns2alt, s.speedupAlt, s.pingPong, s.identical ? "bit-identical" : "DIFFERS", s.potential);
        summary.push_back(s);
    }

    FILE* csv = std::fopen((stem + ".csv").c_str(), "w");
    FILE* json = std::fopen((stem + ".json").c_str(), "w");
    if (!csv || !json) {
        std::fprintf(stderr, "bench_threads: cannot write %s.csv/.json (does --out=%s exist?)\n", stem.c_str(), o.out.c_str());
        return 2;
    }
    std::fprintf(csv, "scene,threads,alternating,rep,seconds,nsPerPairStep,contactsPerPairStep,replaysPerSearch,busyShareMin,cpuShareMin,pingPongNs,potential\n");
    for (const Rep& r : rows)
        std::fprintf(csv, "%s,%d,%d,%d,%.6g,%.6g,%.6g,%.6g,%.4f,%.4f,%.6g,%.17g\n", r.scene.c_str(), r.threads, int(r.alternate), r.rep, r.seconds, r.nsPerPairStep,
                     r.contactsPerPairStep, r.replaysPerSearch, r.busyShareMin, r.cpuShareMin, r.pingPongNs, r.potential);
    std::fclose(csv);
    std::fprintf(json, "{\n \"date\": \"%s\",\n \"pairs\": %d,\n \"steps\": %d,\n \"reps\": %d,\n \"depth\": %g,\n \"period\": %d,\n \"circle\": %g,\n"
                       " \"rock\": %g,\n \"termMargin\": %g,\n \"hardwareThreads\": %u,\n \"summary\": [\n",
                 today().c_str(), o.pairs, o.steps, o.reps, o.depth, kPeriod, kCircle, kRock, ContactTolerances::termMargin,
                 std::thread::hardware_concurrency());
    for (std::size_t i = 0; i < summary.size(); ++i) {
        const Summary& s = summary[i];
        std::fprintf(json, "  {\"scene\": \"%s\", \"nsPerPairStep1\": %.6g, \"nsPerPairStep2\": %.6g, \"nsPerPairStep2Alternating\": %.6g, "
                           "\"speedup\": %.6g, \"speedupAlternating\": %.6g, \"pingPongNs\": %.6g, \"potential\": %.17g, \"bitIdentical\": %s}%s\n",
                     s.scene.c_str(), s.ns1, s.ns2, s.ns2alt, s.speedup, s.speedupAlt, s.pingPong, s.potential, s.identical ? "true" : "false", i + 1 < summary.size() ? "," : "");
    }
    std::fprintf(json, " ],\n \"rows\": [\n");
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Rep& r = rows[i];
        std::fprintf(json, "  {\"scene\": \"%s\", \"threads\": %d, \"alternating\": %s, \"rep\": %d, \"seconds\": %.6g, \"nsPerPairStep\": %.6g, \"contactsPerPairStep\": %.6g, "
                           "\"replaysPerSearch\": %.6g, \"busyShareMin\": %.4f, \"cpuShareMin\": %.4f, \"pingPongNs\": %.6g, \"potential\": %.17g}%s\n",
                     r.scene.c_str(), r.threads, r.alternate ? "true" : "false", r.rep, r.seconds, r.nsPerPairStep, r.contactsPerPairStep, r.replaysPerSearch,
                     r.busyShareMin, r.cpuShareMin, r.pingPongNs, r.potential, i + 1 < rows.size() ? "," : "");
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
