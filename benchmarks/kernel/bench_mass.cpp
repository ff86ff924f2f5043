// Run time against error of the adaptive (non-convex) mass-properties method, and the time of
// the exact convex path on a 300-face polyhedron.
//
//   bench_mass                      Google Benchmark timings (--benchmark_filter=... as usual)
//   bench_mass --csv FILE           the tolerance sweep as CSV (benchmarks/kernel/results/mass_nonconvex.csv)
//
// Sweep: yermis (l = 2) at α = R/(R + l/2) = 0.3 (exact reference by inclusion–exclusion, l/2 ≥ R)
// and α = 0.6 (arms shorter than R: reference = the adaptive method at relTol 1e-11), and the
// dilated L-shaped prism (reference at relTol 1e-11); relTol = 1e-2 … 1e-8.
#include "spheropoly/kernel/MassProperties.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace {

using spheropoly::massProperties;
using Vec       = Eigen::Vector3d;
using Faces     = std::vector<std::vector<int>>;
using Edges     = std::vector<std::array<int, 2>>;
const double pi = 3.141592653589793238462643383279502884;

struct Shape {
	std::string      name;
	std::vector<Vec> v;
	Edges            e;
	Faces            f;
	double           R;
	double           referenceVolume; // NaN: computed at relTol 1e-11
};

Shape yermis(double alpha)
{
	const double l = 2, h = l / 2, R = alpha * h / (1 - alpha);
	Shape        s { "yermis_a" + std::to_string(alpha).substr(0, 3),
                  { { 0, 0, 0 }, { h, 0, 0 }, { -h, 0, 0 }, { 0, h, 0 }, { 0, -h, 0 }, { 0, 0, h }, { 0, 0, -h } },
                  { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 0, 4 }, { 0, 5 }, { 0, 6 } },
                  {},
                  R,
                  std::nan("") };
	if (h >= R) s.referenceVolume = 3 * pi * R * R * l + 4 * pi * R * R * R - 16 * R * R * R + 8 * (2 - std::sqrt(2.0)) * R * R * R;
	return s;
}

Shape lShape()
{
	const double outline[7][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 }, { 0, 1 } };
	Shape        s { "lshape", {}, {}, {}, 0.2, std::nan("") };
	for (double z : { 0.0, 1.0 })
		for (const auto& p : outline)
			s.v.emplace_back(p[0], p[1], z);
	const std::vector<int> r1 { 0, 1, 2, 3, 6 }, r2 { 6, 3, 4, 5 };
	for (const auto& r : { r1, r2 }) {
		s.f.push_back(std::vector<int>(r.rbegin(), r.rend()));
		std::vector<int> top;
		for (int i : r)
			top.push_back(i + 7);
		s.f.push_back(top);
	}
	for (int i = 0; i < 7; ++i)
		s.f.push_back({ i, (i + 1) % 7, (i + 1) % 7 + 7, i + 7 });
	return s;
}

// Hull of 152 points on an ellipsoid (brute force): 300 triangles.
Shape convex300()
{
	std::mt19937                     rng(2);
	std::normal_distribution<double> g;
	Shape                            s { "convex300", {}, {}, {}, 0.1, std::nan("") };
	for (int i = 0; i < 152; ++i) {
		Vec x(g(rng), g(rng), g(rng));
		x.normalize();
		s.v.push_back(Vec(2 * x[0], x[1], 0.7 * x[2]));
	}
	const int n = static_cast<int>(s.v.size());
	for (int i = 0; i < n; ++i)
		for (int j = i + 1; j < n; ++j)
			for (int k = j + 1; k < n; ++k) {
				const Vec nrm   = (s.v[j] - s.v[i]).cross(s.v[k] - s.v[i]);
				int       above = 0, below = 0;
				for (int q = 0; q < n; ++q) {
					const double d = nrm.dot(s.v[q] - s.v[i]);
					above += d > 1e-12;
					below += d < -1e-12;
				}
				if (above == 0) s.f.push_back({ i, j, k });
				else if (below == 0)
					s.f.push_back({ i, k, j });
			}
	return s;
}

void BM_Adaptive(benchmark::State& state, Shape shape)
{
	const double tol         = std::pow(10.0, -double(state.range(0)));
	int          evaluations = 0;
	double       relError    = 0;
	for (auto _ : state) {
		const auto m = massProperties<double>(shape.v, shape.e, shape.f, shape.R, tol);
		evaluations  = m.evaluations;
		relError     = m.relError;
		benchmark::DoNotOptimize(m.volume);
	}
	state.counters["evaluations"] = evaluations;
	state.counters["relError"]    = relError;
}

void BM_Convex300(benchmark::State& state)
{
	const Shape s = convex300();
	for (auto _ : state) {
		const auto m = massProperties<double>(s.v, s.e, s.f, s.R);
		benchmark::DoNotOptimize(m.volume);
	}
	state.counters["faces"] = double(s.f.size());
}

BENCHMARK_CAPTURE(BM_Adaptive, yermis_a03, yermis(0.3))->DenseRange(2, 8, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Adaptive, yermis_a06, yermis(0.6))->DenseRange(2, 8, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Adaptive, lshape, lShape())->DenseRange(2, 8, 1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Convex300)->Unit(benchmark::kMicrosecond);

// Median of `repeats` timings of one call.
template <class F> double medianSeconds(F&& f, int repeats)
{
	std::vector<double> t;
	for (int i = 0; i < repeats; ++i) {
		const auto t0 = std::chrono::steady_clock::now();
		f();
		t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
	}
	std::sort(t.begin(), t.end());
	return t[t.size() / 2];
}

int writeCsv(const char* path)
{
	FILE* out = std::fopen(path, "w");
	if (!out) return 1;
	std::fprintf(out, "shape,relTol,seconds,evaluations,estimatedRelError,trueVolumeRelError,trueInertiaRelError,reference\n");
	for (Shape s : { yermis(0.3), yermis(0.6), lShape() }) {
		const auto   ref      = massProperties<double>(s.v, s.e, s.f, s.R, 1e-11);
		const bool   exactRef = !std::isnan(s.referenceVolume);
		const double Vref     = exactRef ? s.referenceVolume : ref.volume;
		const double Iscale   = ref.principalMoments.maxCoeff();
		for (int k = 2; k <= 8; ++k) {
			const double                       tol = std::pow(10.0, -k);
			spheropoly::MassProperties<double> m {};
			const double                       sec  = medianSeconds([&] { m = massProperties<double>(s.v, s.e, s.f, s.R, tol); }, 5);
			const double                       errI = (m.inertia - ref.inertia).cwiseAbs().maxCoeff() / Iscale;
			std::fprintf(
			        out,
			        "%s,%.0e,%.6g,%d,%.4g,%.4g,%.4g,%s\n",
			        s.name.c_str(),
			        tol,
			        sec,
			        m.evaluations,
			        m.relError,
			        std::abs(m.volume - Vref) / Vref,
			        errI,
			        exactRef ? "exact volume; inertia vs relTol 1e-11" : "relTol 1e-11");
		}
	}
	const Shape  c   = convex300();
	const double sec = medianSeconds([&] { benchmark::DoNotOptimize(massProperties<double>(c.v, c.e, c.f, c.R).volume); }, 21);
	std::fprintf(out, "convex300_exact,0,%.6g,0,0,,,%zu faces\n", sec, c.f.size());
	std::fclose(out);
	return 0;
}

} // namespace

int main(int argc, char** argv)
{
	if (argc == 3 && std::strcmp(argv[1], "--csv") == 0) return writeCsv(argv[2]);
	benchmark::Initialize(&argc, argv);
	benchmark::RunSpecifiedBenchmarks();
	return 0;
}
