#ifndef mfFrameFiles_h
#define mfFrameFiles_h
// Frame-field files read by CubeCover and the hex-meshing tools built on it, written beside a
// Medit .mesh of the same tets:
//
//   .fra   "FRA 1", then "ntets 3 1", then for each tet in mesh order 3 lines of 3 numbers:
//          its three frame vectors (the columns of F = A^{-1} R), one per line.
//   .perm  "PERM 1", then "ntets nfaces 3", then one line per listed face (nfaces lines): the two
//          0-based tet ids a b and, for each frame vector i of tet a, the signed 1-based index of
//          the vector of tet b it matches (+-1..3). Only faces whose matching is not the identity
//          are listed.
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace mf {
class AtomicFile;

struct FaceMatching
{
  int tetA = -1;
  int tetB = -1;
  /// targetAxis[i] = +-(j + 1): vector i of tet a corresponds to +-vector j of tet b.
  std::array<int, 3> targetAxis{{1, 2, 3}};
};

/// frames[t].col(i) is frame vector i of tet t. Throws mf::InputError on I/O errors and on a
/// non-finite frame (which readFra would reject).
void writeFra(const std::string& path, const std::vector<Eigen::Matrix3d>& frames);
/// The same into `file`, uncommitted: a caller writing several files that belong together
/// (`export`: .fra, .mesh, .perm) commits them only when all are written.
void writeFra(AtomicFile& file, const std::vector<Eigen::Matrix3d>& frames);
/// Throws mf::InputError on a missing file, a bad header, or a truncated or non-finite value.
std::vector<Eigen::Matrix3d> readFra(const std::string& path);

/// Throws mf::InputError on I/O errors, and, before creating the file, on a face whose axes are
/// not a signed permutation of 1 2 3 or whose tets are outside [0, numberOfTets).
void writePerm(const std::string& path, int numberOfTets, const std::vector<FaceMatching>& faces);
/// The same into `file`, uncommitted (see writeFra).
void writePerm(AtomicFile& file, int numberOfTets, const std::vector<FaceMatching>& faces);
/// Returns the listed faces; numberOfTets receives the count from the header. Throws
/// mf::InputError on a bad header, truncation, tets out of range or axes that are not a signed
/// permutation.
std::vector<FaceMatching> readPerm(const std::string& path, int& numberOfTets);

/// The signed-permutation form of an octahedral matching G (G e_i = s e_j  ->  +-(j + 1)).
/// Throws mf::InputError if G is not a signed permutation matrix.
std::array<int, 3> signedAxes(const Eigen::Matrix3d& G);
} // namespace mf

#endif
