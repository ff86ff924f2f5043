// Micro-benchmarks of the kernel's distance queries against straightforward textbook routines
// (tests/kernel/tools/TextbookDistances.hpp), measured in the same run on the same inputs.
// Each benchmark cycles through a pool of 1024 random queries (so branch prediction cannot learn one
// case); one iteration = one query, so the reported time is ns per query.
//
// Counter "flops": hand count of the floating-point operations (+ - * / sqrt acos, each 1; compares
// and min/max not counted) on the path the pool takes, averaged over the pool where paths differ:
//   distPointSegment, interior path: 46 (shift 6, two squared norms 10, scale and thresholds 4,
//     w.d 5, two snap tests 3, t 1, closest 6, residual and its norm 11); vertex paths fewer.
//   textbook point-segment: 31 (d, w 6, d.d 5, dot 5, division 1, closest 6, residual 3, norm 5).
//   distSegmentSegment, generic path: 133 when the minimiser has t = 0 or 1, 149 when 0 < t < 1
//     (shifts 9, three squared norms 15, scale and thresholds 4, n = d1 x d2 and |n|^2 14, d1.r and
//     d1.d2 10, parallel test 2, d2.r, d1 x r, n.(d1 x r) and two sums 21, a h at both ends 16, s from
//     t 3, two snaps 10, residual 17, closest points 12; inside (0,1): break points 7, h at them 4,
//     interpolation 5). The counter is the pool average, from the measured fraction with 0 < t < 1.
//   textbook segment-segment: 66 (shifts 9, five dots 25, determinant 3, s 4, t 3, re-solve 2,
//     closest points 12, residual 8).
//   distPointPolygon: 15 + 35 n on the face path (height 8, per edge: e, w 6, two squared norms 11,
//     thresholds 3, N x e 9, sigma 5, test 1; face: h^2 and closest 7) plus 46 per edge that the
//     point does not see strictly from inside (the pool's average count is measured).
//   textbook point-polygon: 16 + 31 n (height 8, projection 6, the 2 pi test 2; per vertex: two
//     normalisations 24 (3 sub, 5 norm^2, sqrt, 3 div each), dot 5, acos 1, sum 1), plus 31 n when the
//     projection is outside (textbook point-segment on every edge; the pool's fraction is measured).
#include <spheropoly/kernel/DistPointPolygon.hpp>
#include <spheropoly/kernel/DistPointSegment.hpp>
#include <spheropoly/kernel/DistSegmentSegment.hpp>

#include "../../tests/kernel/tools/TextbookDistances.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace spheropoly;
using V = Vec3<double>;

namespace {

constexpr int kPool = 1024;

struct Rng {
	std::mt19937_64 gen { 2024 };
	double          uni(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
	V               box(double h) { return V(uni(-h, h), uni(-h, h), uni(-h, h)); }
};

struct SegmentPool {
	std::vector<std::array<V, 4>> cases;
};

SegmentPool makeSegments(bool nearParallel)
{
	Rng         rng;
	SegmentPool pool;
	for (int i = 0; i < kPool; ++i) {
		if (!nearParallel) {
			pool.cases.push_back({ rng.box(1), rng.box(1), rng.box(1), rng.box(1) });
			continue;
		}
		const V      a0 = rng.box(1), a1 = rng.box(1), dir = a1 - a0;
		const V      w      = dir.cross(rng.box(1)).normalized();
		const double theta  = std::pow(10.0, rng.uni(-12, -4));
		const V      turned = std::cos(theta) * dir + std::sin(theta) * dir.norm() * w;
		const V      b0     = a0 + rng.uni(-0.5, 0.5) * dir + rng.uni(0, 1e-3) * w;
		pool.cases.push_back({ a0, a1, b0, V(b0 + rng.uni(0.5, 1.5) * turned) });
	}
	return pool;
}

struct PolygonPool {
	int              n;
	std::vector<V>   vertices; // polygon i: vertices[i n .. i n + n - 1]
	std::vector<int> loop;
	std::vector<V>   points, normals;
	double           meanEdgesOutside = 0; // edges the point does not see from inside, pool average
};

PolygonPool makePolygons(int n)
{
	Rng         rng;
	PolygonPool pool { n, {}, {}, {}, {}, 0 };
	for (int k = 0; k < n; ++k)
		pool.loop.push_back(k);
	long outside = 0;
	for (int i = 0; i < kPool; ++i) {
		// a regular n-gon of random size and pose; the point around it (about half above the face)
		Eigen::Quaterniond q(rng.uni(-1, 1), rng.uni(-1, 1), rng.uni(-1, 1), rng.uni(-1, 1));
		q.normalize();
		const V      centre = rng.box(10);
		const double radius = rng.uni(0.5, 2);
		for (int k = 0; k < n; ++k) {
			const double ang = 2 * M_PI * k / n;
			pool.vertices.push_back(centre + q * V(radius * std::cos(ang), radius * std::sin(ang), 0));
		}
		const V normal = q * V(0, 0, 1);
		const V p      = centre + q * V(rng.uni(-1.4, 1.4) * radius, rng.uni(-1.4, 1.4) * radius, rng.uni(-1, 1) * radius);
		pool.normals.push_back(normal);
		pool.points.push_back(p);
		for (int k = 0; k < n; ++k) {
			const V& a = pool.vertices[i * n + k];
			const V& b = pool.vertices[i * n + (k + 1) % n];
			outside += normal.cross(b - a).dot(p - a) <= 0;
		}
	}
	pool.meanEdgesOutside = static_cast<double>(outside) / kPool;
	return pool;
}

const SegmentPool& genericSegments()
{
	static const SegmentPool pool = makeSegments(false);
	return pool;
}
const SegmentPool& nearParallelSegments()
{
	static const SegmentPool pool = makeSegments(true);
	return pool;
}
const PolygonPool& polygons(int n)
{
	static const PolygonPool triangles = makePolygons(3), hexagons = makePolygons(6);
	return n == 3 ? triangles : hexagons;
}

// ---- point-segment ------------------------------------------------------------------------------
void BM_PointSegment_Kernel(benchmark::State& state)
{
	const auto& pool = genericSegments().cases;
	std::size_t i    = 0;
	for (auto _ : state) {
		const auto& c = pool[i++ & (kPool - 1)];
		benchmark::DoNotOptimize(distPointSegment(c[0], c[1], c[2]));
	}
	state.counters["flops"] = 46;
}
void BM_PointSegment_Textbook(benchmark::State& state)
{
	const auto& pool = genericSegments().cases;
	std::size_t i    = 0;
	for (auto _ : state) {
		const auto& c = pool[i++ & (kPool - 1)];
		benchmark::DoNotOptimize(textbook::pointSegment(c[0], c[1], c[2]));
	}
	state.counters["flops"] = 31;
}

// ---- segment-segment ----------------------------------------------------------------------------
template <bool NearParallel> void BM_SegmentSegment_Kernel(benchmark::State& state)
{
	const auto& pool = (NearParallel ? nearParallelSegments() : genericSegments()).cases;
	std::size_t i    = 0;
	for (auto _ : state) {
		const auto& c = pool[i++ & (kPool - 1)];
		benchmark::DoNotOptimize(distSegmentSegment(c[0], c[1], c[2], c[3]));
	}
	double interior = 0; // fraction of the pool whose minimiser has 0 < t < 1
	for (const auto& c : pool) {
		const double t = distSegmentSegment(c[0], c[1], c[2], c[3]).t;
		interior += (t > 0 && t < 1) ? 1.0 / kPool : 0.0;
	}
	state.counters["flops"]      = 133 + 16 * interior;
	state.counters["t_interior"] = interior;
}
template <bool NearParallel> void BM_SegmentSegment_Textbook(benchmark::State& state)
{
	const auto& pool = (NearParallel ? nearParallelSegments() : genericSegments()).cases;
	std::size_t i    = 0;
	for (auto _ : state) {
		const auto& c = pool[i++ & (kPool - 1)];
		double      s, t;
		benchmark::DoNotOptimize(textbook::segmentSegment(c[0], c[1], c[2], c[3], s, t));
		benchmark::DoNotOptimize(s);
		benchmark::DoNotOptimize(t);
	}
	state.counters["flops"] = 66;
}

// ---- point-polygon ------------------------------------------------------------------------------
template <int N> void BM_PointPolygon_Kernel(benchmark::State& state)
{
	const PolygonPool& pool = polygons(N);
	std::size_t        i    = 0;
	for (auto _ : state) {
		const std::size_t k = i++ & (kPool - 1);
		benchmark::DoNotOptimize(distPointPolygon(pool.points[k], &pool.vertices[k * N], pool.loop.data(), N, pool.normals[k]));
	}
	state.counters["flops"]         = 15 + 35 * N + 46 * pool.meanEdgesOutside;
	state.counters["edges_outside"] = pool.meanEdgesOutside;
}
template <int N> void BM_PointPolygon_Textbook(benchmark::State& state)
{
	const PolygonPool& pool            = polygons(N);
	std::size_t        i               = 0;
	double             outsideFraction = 0;
	for (std::size_t k = 0; k < kPool; ++k) {
		bool out = false;
		for (int e = 0; e < N; ++e) {
			const V& a = pool.vertices[k * N + e];
			const V& b = pool.vertices[k * N + (e + 1) % N];
			out        = out || pool.normals[k].cross(b - a).dot(pool.points[k] - a) <= 0;
		}
		outsideFraction += out ? 1.0 / kPool : 0.0;
	}
	for (auto _ : state) {
		const std::size_t k = i++ & (kPool - 1);
		benchmark::DoNotOptimize(textbook::pointPolygon(pool.points[k], &pool.vertices[k * N], pool.loop.data(), N, pool.normals[k]));
	}
	state.counters["flops"] = 16 + 31 * N + 31 * N * outsideFraction;
}

} // namespace

BENCHMARK(BM_PointSegment_Kernel);
BENCHMARK(BM_PointSegment_Textbook);
BENCHMARK_TEMPLATE(BM_SegmentSegment_Kernel, false)->Name("BM_SegmentSegmentGeneric_Kernel");
BENCHMARK_TEMPLATE(BM_SegmentSegment_Textbook, false)->Name("BM_SegmentSegmentGeneric_Textbook");
BENCHMARK_TEMPLATE(BM_SegmentSegment_Kernel, true)->Name("BM_SegmentSegmentNearParallel_Kernel");
BENCHMARK_TEMPLATE(BM_SegmentSegment_Textbook, true)->Name("BM_SegmentSegmentNearParallel_Textbook");
BENCHMARK_TEMPLATE(BM_PointPolygon_Kernel, 3)->Name("BM_PointTriangle_Kernel");
BENCHMARK_TEMPLATE(BM_PointPolygon_Textbook, 3)->Name("BM_PointTriangle_Textbook");
BENCHMARK_TEMPLATE(BM_PointPolygon_Kernel, 6)->Name("BM_PointHexagon_Kernel");
BENCHMARK_TEMPLATE(BM_PointPolygon_Textbook, 6)->Name("BM_PointHexagon_Textbook");

BENCHMARK_MAIN();
