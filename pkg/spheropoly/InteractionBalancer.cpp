#include <pkg/spheropoly/InteractionBalancer.hpp>
#include <pkg/spheropoly/SpheroPolyGeom.hpp>

#include <core/Interaction.hpp>
#include <core/InteractionContainer.hpp>
#include <core/Omega.hpp>
#include <core/Scene.hpp>

#include <algorithm>
#include <functional>
#include <numeric>
#include <queue>
#include <stdexcept>

#ifdef YADE_OPENMP
#include <omp.h>
#endif

namespace yade {

YADE_PLUGIN((InteractionBalancer));

namespace {
	// The cost model, in units of a SpheroPolyGeom pair that replays no kept feature pair. A
	// kept pair is one distance query (half a unit); a contact adds the inclusion-exclusion and the
	// Law2's spring (two units). A potential interaction with no geometry yet ends at the Ig2's
	// bounding-sphere test. These are relative weights: only the ranking and the sums matter.
	constexpr Real        costNoGeom      = 0.1;
	constexpr Real        costPair        = 1;
	constexpr Real        costPerKeptPair = 0.5;
	constexpr Real        costPerContact  = 2;
	constexpr std::size_t minSlice        = 4; // interactions per slice at least

	struct Shares {
		Real firstHalf = 0, peak = 0;
	};
	// How the costs c (in container order) fall on the first half and on `blocks` equal slices.
	Shares shares(const std::vector<Real>& c, std::size_t blocks)
	{
		Shares     s;
		const auto n     = c.size();
		const Real total = std::accumulate(c.begin(), c.end(), Real(0));
		if (!(total > 0)) return s;
		for (std::size_t b = 0; b < blocks; ++b) {
			const Real slice = std::accumulate(c.begin() + n * b / blocks, c.begin() + n * (b + 1) / blocks, Real(0));
			s.peak           = std::max(s.peak, slice / total * Real(blocks));
		}
		s.firstHalf = std::accumulate(c.begin(), c.begin() + n / 2, Real(0)) / total;
		return s;
	}
}

Real InteractionBalancer::cost(const Interaction& I)
{
	if (!I.geom) return costNoGeom;
	if (I.geom->getClassIndex() != SpheroPolyGeom::getClassIndexStatic()) return costPair;
	const auto& g    = static_cast<const SpheroPolyGeom&>(*I.geom);
	const Real  kept = g.cache.termsValid ? Real(g.cache.terms.size()) : 0;
	return costPair + costPerKeptPair * kept + costPerContact * Real(g.size());
}

bool InteractionBalancer::isActivated()
{
#ifdef YADE_OPENMP
	if (omp_get_max_threads() < 2) return false; // one thread: nothing to balance
	return PeriodicEngine::isActivated();
#else
	return false;
#endif
}

void InteractionBalancer::action() { reorder(*scene); }

void InteractionBalancer::balance() { reorder(*Omega::instance().getScene()); }

void InteractionBalancer::postLoad(InteractionBalancer&)
{
	if (blocks < 1) {
		const int bad = blocks;
		blocks        = lastBlocks;
		throw std::invalid_argument("InteractionBalancer.blocks must be >= 1 (got " + std::to_string(bad) + ")");
	}
	lastBlocks = blocks;
}

void InteractionBalancer::reorder(Scene& sc)
{
	InteractionContainer& ic = *sc.interactions;
	// YADE's own users of the container's lock (insert, erase, clear, the OpenGL renderer) wait
	// while the slots are rewritten, and no slot is ever empty: the new order is built from copies
	// and written back one slot at a time. (Not the GIL: Python holds it while O.reset() or
	// O.stop() waits for the simulation thread, which would then wait for it; YADE's Python access
	// to the container takes no lock.)
	const std::lock_guard<std::mutex> lock(ic.drawloopmutex);
	const std::size_t                 n = ic.size();
	if (n < 2) return;
	std::vector<Real> c(n);
	for (std::size_t i = 0; i < n; ++i)
		c[i] = cost(*ic[i]);
	// Slices of at least minSlice interactions (a slice of one could not balance anything).
	const std::size_t B      = std::max<std::size_t>(1, std::min<std::size_t>(std::size_t(blocks), n / minSlice));
	const Shares      before = shares(c, B);

	// Deal the interactions, most costly first, each to the open slice of least cost so far (a
	// slice closes when it holds its n / B interactions). Ties go to the slices in bit-reversed
	// order (0, B/2, B/4, 3B/4, ...), so that a few costly pairs, one per slice, are spread over
	// the whole container and not dealt to its front.
	std::vector<std::size_t> byCost(n);
	std::iota(byCost.begin(), byCost.end(), 0);
	std::stable_sort(byCost.begin(), byCost.end(), [&](std::size_t a, std::size_t b) { return c[a] > c[b]; });
	std::vector<std::size_t> start(B + 1), room(B);
	for (std::size_t b = 0; b <= B; ++b)
		start[b] = n * b / B;
	for (std::size_t b = 0; b < B; ++b)
		room[b] = start[b + 1] - start[b];
	int bits = 0;
	while ((std::size_t(1) << bits) < B)
		++bits;
	const auto spread = [bits](std::size_t b) {
		std::size_t r = 0;
		for (int k = 0; k < bits; ++k)
			r |= ((b >> k) & 1) << (bits - 1 - k);
		return r; // distinct for distinct b < 2^bits
	};
	struct Load {
		Real        cost;
		std::size_t rank, slice;
		bool        operator>(const Load& o) const { return cost > o.cost || (cost == o.cost && rank > o.rank); }
	};
	std::priority_queue<Load, std::vector<Load>, std::greater<Load>> open;
	for (std::size_t b = 0; b < B; ++b)
		open.push({ Real(0), spread(b), b });
	std::vector<std::size_t> sliceOf(n);
	for (const std::size_t i : byCost) {
		const Load l = open.top();
		open.pop();
		sliceOf[i] = l.slice;
		if (--room[l.slice] > 0) open.push({ l.cost + c[i], l.rank, l.slice });
	}
	// Within a slice, the container's order (pairs found together stay together).
	std::vector<shared_ptr<Interaction>> order(n);
	std::vector<Real>                    cNew(n);
	for (std::size_t i = 0; i < n; ++i) {
		const std::size_t at = start[sliceOf[i]]++;
		order[at]            = ic[i]; // a copy: the slot stays filled until rewritten
		cNew[at]             = c[i];
	}
	// The container finds an interaction's slot by its linIx (erase moves the last one there).
	for (std::size_t i = 0; i < n; ++i) {
		order[i]->linIx = int(i);
		ic[i]           = std::move(order[i]);
	}
	const Shares after = shares(cNew, B);
	firstHalfBefore    = before.firstHalf;
	peakBefore         = before.peak;
	firstHalfAfter     = after.firstHalf;
	peakAfter          = after.peak;
	++reorders;
}

} // namespace yade
