// Features.hpp -- vector type and feature codes shared by every kernel query.
//
// A query reports *where* its closest point lies as a Feature of that query's own input, in the
// query's LOCAL numbering (the caller maps it to global shape indices):
//   segment [p0,p1]:            Vertex 0 (= p0), Vertex 1 (= p1), Edge 0 (the open interior);
//   polygon with loop v[0..n-1]: Vertex k (= v[k]), Edge k (the open edge v[k] -> v[(k+1)%n]),
//                                Face 0 (the open interior).
// Tie rule, common to all queries: a closest point within Tolerances<Real>::featureRel() times the
// query's length scale of a vertex is reported as that Vertex (and snapped onto it exactly); one
// within that distance of an edge (and not of a vertex) is reported as that Edge. So the same
// geometric situation gets the same code whatever the query, and a code never flickers between
// "Edge with t = 0" and "Vertex".
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry> // cross products
#include <cstdint>

namespace spheropoly {

template <class Real> using Vec3 = Eigen::Matrix<Real, 3, 1>;

enum class FeatureType : std::uint8_t { Vertex = 0, Edge = 1, Face = 2 };

struct Feature {
	FeatureType type;
	int         index;

	static constexpr Feature vertex(int k) { return Feature { FeatureType::Vertex, k }; }
	static constexpr Feature edge(int k) { return Feature { FeatureType::Edge, k }; }
	static constexpr Feature face(int k = 0) { return Feature { FeatureType::Face, k }; }

	constexpr bool operator==(const Feature& other) const { return type == other.type && index == other.index; }
	constexpr bool operator!=(const Feature& other) const { return !(*this == other); }
};

} // namespace spheropoly
