//- Ekijoka: what the immersed boundary takes of the two-phase flow (the
//  shared createCoupling.H and coupledTimeStep.H ask for rhoIb()): the
//  mixture density rho of createFields.H, the one the momentum equation
//  holds, and pIb(), the pressure the linear solver solves for (p_rgh; its
//  first guess: pressureExtrapolation). Nothing is allocated.
auto rhoIb = [&]() -> const volScalarField& { return rho; };
auto pIb = [&]() -> volScalarField& { return p_rgh; };
