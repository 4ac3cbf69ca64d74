//- The volume-fraction method of fvSolution solvers.<alpha1> `method`
//  (vofAdvection library), or none: then alphaControls.H and
//  alphaEqnSubCycle.H are interFoam's own and the solver is interFoam's.
autoPtr<vofAdvection> vofAdvector
(
    vofAdvection::selected(alpha1) ? vofAdvection::New(alpha1, phi, U) : nullptr
);
