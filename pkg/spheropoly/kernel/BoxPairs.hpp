// BoxPairs.hpp -- the pairs of boxes of two lists that come within a distance of each other, found
// through a uniform grid instead of by testing every pair.
//
// Boxes are given by callbacks lo(k, d), hi(k, d) (position k in a list, axis d); a point is a box
// of zero size. A pair (o, i) of an outer and an inner box is kept when (BoxPairGrid::near)
//  * on every axis d: hiI(i, d) + pad >= loO(o, d) and hiO(o, d) + pad >= loI(i, d), and
//  * the boxes are at most pad apart: sum over d of gap_d^2 <= pad^2, gap_d the boxes' gap along d
//    (0 where they overlap),
// evaluated in exactly the floating-point operations of `near`, so the result is the set that a
// nested loop with `near` keeps, in the same order ("for o: for i"). Features inside the boxes
// that are closer than pad (less rounding) pass both tests.
//
// How: each inner box, widened by the pad on its upper side, is filed into the cells of a uniform
// grid it overlaps; each outer box, widened the same way, visits the cells it overlaps and tests
// the inner boxes filed there. Cell indices are a monotone function of the coordinate, clamped to
// the grid, so two widened intervals that overlap always share a cell on every axis: no pair is
// missed, whatever the cell size. The cells are as large as the mean widened box (no smaller than
// the outer or the inner boxes' mean), and never more than about two per inner box. The grid covers
// the overlap of the two lists' widened bounding boxes; boxes outside it (no partner possible,
// by the same comparisons) are skipped. Cost: O(nO + nI + cells + visited boxes + pairs), so for
// boxes of bounded size the boxes near each other, not nO * nI, set it.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace spheropoly {

template <class Real> class BoxPairGrid {
public:
	using Vec3 = Eigen::Matrix<Real, 3, 1>;

	// Squared distance of the boxes (lo1, hi1) and (lo2, hi2).
	static Real sqrGap(const Vec3& lo1, const Vec3& hi1, const Vec3& lo2, const Vec3& hi2)
	{
		Real s = 0;
		for (int d = 0; d < 3; ++d) {
			const Real g = std::max(std::max(lo1[d] - hi2[d], lo2[d] - hi1[d]), Real(0));
			s += g * g;
		}
		return s;
	}
	// The test of a pair: outer box (loO, hiO) and inner box (loI, hiI).
	static bool near(const Vec3& loO, const Vec3& hiO, const Vec3& loI, const Vec3& hiI, Real pad)
	{
		for (int d = 0; d < 3; ++d)
			if (!(hiI[d] + pad >= loO[d] && hiO[d] + pad >= loI[d])) return false;
		return sqrGap(loO, hiO, loI, hiI) <= pad * pad;
	}
	// The kept pairs (o, i) of positions, sorted by o then i; valid until the next call.
	template <class LoO, class HiO, class LoI, class HiI>
	const std::vector<std::pair<int, int>>& pairs(int nO, LoO loO, HiO hiO, int nI, LoI loI, HiI hiI, Real pad)
	{
		pairs_.clear();
		if (nO <= 0 || nI <= 0) return pairs_;
		widened(nO, loO, hiO, pad, oLo_, oHr_, oHi_);
		widened(nI, loI, hiI, pad, iLo_, iHr_, iHi_);
		pad2_ = pad * pad;
		layout(nO, nI);
		file(nI);
		visit(nO);
		return pairs_;
	}
	// Of the last call: how many cells the grid had, and how many inner boxes the outer ones looked at.
	long cells() const { return long(cellStart_.size()) - 1; }
	long looked() const { return looked_; }

private:
	std::vector<Vec3>                oLo_, oHr_, oHi_, iLo_, iHr_, iHi_; // boxes: lower, upper and upper widened by the pad
	Real                             pad2_ = 0;
	Vec3                             origin_, invH_;                                  // of the grid: cell of x on axis d = (x - origin) * invH
	int                              n_[3] = { 1, 1, 1 };                             // cells per axis
	Vec3                             oMin_, oMax_, iMin_, iMax_;                      // lowest lower and highest (widened) upper sides of each list
	std::vector<int>                 cellStart_, cellItems_, stamp_, found_, ranges_; // ranges_: cells of each inner box (range())
	std::vector<std::pair<int, int>> pairs_;
	long                             looked_ = 0;

	template <class Lo, class Hi> static void widened(int n, Lo lo, Hi hi, Real pad, std::vector<Vec3>& l, std::vector<Vec3>& h, std::vector<Vec3>& hp)
	{
		l.resize(n);
		h.resize(n);
		hp.resize(n);
		for (int k = 0; k < n; ++k)
			for (int d = 0; d < 3; ++d) {
				l[k][d]  = lo(k, d);
				h[k][d]  = hi(k, d);
				hp[k][d] = h[k][d] + pad;
			}
	}
	// Can the box (l, h) of one list pair with any box of the other, whose lowest lower sides
	// are lo and highest (widened) upper sides hi? The comparisons of the pair test against the
	// extremes: a box that fails has no partner.
	static bool reaches(const Vec3& l, const Vec3& h, const Vec3& lo, const Vec3& hi)
	{
		for (int d = 0; d < 3; ++d)
			if (!(h[d] >= lo[d] && hi[d] >= l[d])) return false;
		return true;
	}
	// The region, the cell size and the cell counts.
	void layout(int nO, int nI)
	{
		const Real inf = std::numeric_limits<Real>::infinity();
		oMin_ = iMin_ = Vec3::Constant(inf);
		oMax_ = iMax_ = Vec3::Constant(-inf);
		Vec3 oSum = Vec3::Zero(), iSum = Vec3::Zero();
		for (int k = 0; k < nO; ++k) {
			oMin_ = oMin_.cwiseMin(oLo_[k]);
			oMax_ = oMax_.cwiseMax(oHi_[k]);
			oSum += oHi_[k] - oLo_[k];
		}
		for (int k = 0; k < nI; ++k) {
			iMin_ = iMin_.cwiseMin(iLo_[k]);
			iMax_ = iMax_.cwiseMax(iHi_[k]);
			iSum += iHi_[k] - iLo_[k];
		}
		const Vec3 domLo = oMin_.cwiseMax(iMin_), domHi = oMax_.cwiseMin(iMax_);
		const Vec3 h0 = (oSum / Real(nO)).cwiseMax(iSum / Real(nI));
		// Cells per axis for a cell size h0 * s, at most about 2 nI + 8 cells in all.
		const double maxCells = 2.0 * nI + 8;
		double       count[3], total = 1;
		for (int d = 0; d < 3; ++d) {
			// (disjoint lists, span < 0: one cell; the boxes' own tests in file() and visit() reject them)
			const double span = domLo[d] <= domHi[d] ? double(domHi[d] - domLo[d]) : 0.0, h = double(h0[d]);
			count[d] = h > 0 ? std::min(std::ceil(span / h), maxCells) : maxCells;
			count[d] = std::max(1.0, span > 0 ? count[d] : 1.0);
			total *= count[d];
		}
		if (total > maxCells) { // coarser cells, the same factor on every axis of more than one cell
			for (int pass = 0; pass < 3 && total > maxCells; ++pass) {
				int many = 0;
				for (double c : count)
					many += c > 1;
				const double f = std::pow(total / maxCells, 1.0 / std::max(1, many));
				total          = 1;
				for (double& c : count) {
					c = std::max(1.0, std::floor(c / f));
					total *= c;
				}
			}
		}
		for (int d = 0; d < 3; ++d) {
			n_[d]           = int(count[d]);
			const Real span = domHi[d] - domLo[d];
			origin_[d]      = domLo[d];
			invH_[d]        = span > 0 && n_[d] > 1 ? Real(n_[d]) / span : Real(0);
		}
	}
	// Cell of coordinate x along d: monotone non-decreasing in x, clamped to the grid.
	int cell(Real x, int d) const
	{
		const double t = double((x - origin_[d]) * invH_[d]);
		return int(std::min(std::max(0.0, t), double(n_[d] - 1))); // max(0, NaN) is 0
	}
	// Cells of box (l, h): first and last index along each axis.
	void range(const Vec3& l, const Vec3& h, int r[6]) const
	{
		for (int d = 0; d < 3; ++d) {
			r[2 * d]     = cell(l[d], d);
			r[2 * d + 1] = cell(h[d], d);
		}
	}
	// Inner boxes into the cells they overlap (counting sort: cellStart_, cellItems_).
	void file(int nI)
	{
		const int nc = n_[0] * n_[1] * n_[2], nx = n_[0], ny = n_[1];
		cellStart_.assign(nc + 2, 0);
		ranges_.resize(6 * std::size_t(nI));
		int* count = cellStart_.data() + 2; // count[c] at c + 2: after the prefix sum, cellStart_[c + 1] is where cell c's fill starts
		for (int k = 0; k < nI; ++k) {
			int* r = &ranges_[6 * std::size_t(k)];
			if (!reaches(iLo_[k], iHi_[k], oMin_, oMax_)) {
				r[0] = 1; // empty range: x0 > x1
				r[1] = 0;
				continue;
			}
			range(iLo_[k], iHi_[k], r);
			for (int z = r[4]; z <= r[5]; ++z)
				for (int y = r[2]; y <= r[3]; ++y)
					for (int x = r[0]; x <= r[1]; ++x)
						++count[(z * ny + y) * nx + x];
		}
		for (int c = 0; c < nc; ++c)
			cellStart_[c + 2] += cellStart_[c + 1];
		cellItems_.resize(cellStart_[nc + 1]);
		int* fill = cellStart_.data() + 1; // advances each cell's start to the next one's: then cellStart_[c] .. cellStart_[c + 1] is cell c
		for (int k = 0; k < nI; ++k) {
			const int* r = &ranges_[6 * std::size_t(k)];
			for (int z = r[4]; z <= r[5]; ++z)
				for (int y = r[2]; y <= r[3]; ++y)
					for (int x = r[0]; x <= r[1]; ++x)
						cellItems_[fill[(z * ny + y) * nx + x]++] = k;
		}
		cellStart_.pop_back();
	}
	// Each outer box against the inner boxes of its cells, in the order of the nested loop.
	void visit(int nO)
	{
		stamp_.assign(iLo_.size(), -1);
		long       looked = 0;
		const int  nx = n_[0], ny = n_[1];
		const int* start = cellStart_.data();
		const int* items = cellItems_.data();
		int*       stamp = stamp_.data();
		for (int o = 0; o < nO; ++o) {
			const Vec3 &l = oLo_[o], &h = oHi_[o];
			if (!reaches(l, h, iMin_, iMax_)) continue;
			found_.clear();
			int r[6];
			range(l, h, r);
			for (int z = r[4]; z <= r[5]; ++z)
				for (int y = r[2]; y <= r[3]; ++y) {
					const int row = (z * ny + y) * nx;
					for (int j = start[row + r[0]], end = start[row + r[1] + 1]; j < end; ++j) { // the row's cells are contiguous
						const int i = items[j];
						if (stamp[i] == o) continue; // already seen in another cell
						stamp[i] = o;
						++looked;
						const Vec3 &li = iLo_[i], &hi = iHi_[i];
						// near(): the per-axis test on the widened sides, then the distance
						if (hi[0] >= l[0] && h[0] >= li[0] && hi[1] >= l[1] && h[1] >= li[1] && hi[2] >= l[2] && h[2] >= li[2]
						    && sqrGap(l, oHr_[o], li, iHr_[i]) <= pad2_)
							found_.push_back(i);
					}
				}
			std::sort(found_.begin(), found_.end());
			for (int i : found_)
				pairs_.emplace_back(o, i);
		}
		looked_ = looked;
	}
};

} // namespace spheropoly
