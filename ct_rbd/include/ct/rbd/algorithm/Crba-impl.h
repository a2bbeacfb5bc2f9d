#pragma once

namespace ct {
namespace rbd {

template <typename S>
const MatrixX<S>& crba(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                       const VectorX<Nd<S>>& q) {
    detail::checkVector(q, model.nJoints(), "crba", "q");
    data.X0[0] = SpatialTransform<S>();
    detail::computeTransforms(model, data, q);
    const int n = model.nBodies();
    const int offset = model.floatingBase() ? 6 : 0;
    for (int i = 0; i < n; ++i)
        data.IA[i] = model.inertiaMatrix(i);
    for (int i = n - 1; i > 0; --i)
        data.IA[model.parent(i)] += data.Xup[i].transformInertiaToParent(data.IA[i]);
    for (int i = n - 1; i > 0; --i) {
        ForceVector<S> F = data.IA[i] * model.motionSubspace(i);
        const int row = offset + i - 1;
        data.M(row, row) = model.motionSubspace(i).dot(F);
        int j = i;
        while (model.parent(j) > 0) {
            F = data.Xup[j].applyTransposeForce(F);
            j = model.parent(j);
            data.M(row, offset + j - 1) = model.motionSubspace(j).dot(F);
            data.M(offset + j - 1, row) = data.M(row, offset + j - 1);
        }
        if (model.floatingBase()) {
            // The base's motion subspace is the identity: the coupling column is F in base
            // coordinates.
            F = data.Xup[j].applyTransposeForce(F);
            data.M.template block<6, 1>(0, row) = F;
            data.M.template block<1, 6>(row, 0) = F.transpose();
        }
    }
    if (model.floatingBase())
        data.M.template topLeftCorner<6, 6>() = data.IA[0];
    return data.M;
}

}  // namespace rbd
}  // namespace ct
