"""Small OpenFOAM + LIGGGHTS cases built in Python (tests, benchmarks): a closed box of
water at rest (or air), a LIGGGHTS deck, constant/demProperties and
constant/sceneProperties."""
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

from .foamfile import foam_file, write_field


def deck_header(lo, hi, dt=1e-5, gravity=(0, 0, -1), g=9.81, periodic="f f f",
                kn=1.0e4, kt=2.5e3, gamman=0.5, gammat=0.25, friction=0.5):
    """The start of a LIGGGHTS deck for a box lo-hi with gravity and the coupling fixes
    expected by interIbDemFoam (contacts: linear spring-dashpot, kn kt in N/m, gamman
    gammat in N s/m)."""
    gx, gy, gz = gravity
    return f"""atom_style granular
atom_modify map array
boundary {periodic}
newton off
communicate single vel yes
units si
region box block {lo[0]} {hi[0]} {lo[1]} {hi[1]} {lo[2]} {hi[2]} units box
create_box 1 box
neighbor 0.001 bin
neigh_modify delay 0
fix kn all property/global kn peratomtypepair 1 {kn!r}
fix kt all property/global kt peratomtypepair 1 {kt!r}
fix cn all property/global gamman_abs peratomtypepair 1 {gamman!r}
fix ct all property/global gammat_abs peratomtypepair 1 {gammat!r}
fix mu all property/global coefficientFriction peratomtypepair 1 {friction!r}
pair_style gran model hooke/stiffness tangential history absolute_damping on
pair_coeff * *
timestep {dt!r}
fix gravi all gravity {g} vector {gx} {gy} {gz}
"""


DECK_FOOTER = """fix integr all nve/sphere
fix cfd all couple/cfd couple_every 1 mpi
fix cfd2 all couple/cfd/force transfer_density yes
"""


@dataclass
class BoxCase:
    """A closed box full of water at rest, with a LIGGGHTS deck in DEM/in.liggghts."""

    root: Path
    lo: tuple = (0.0, 0.0, 0.0)
    hi: tuple = (0.1, 0.1, 0.1)
    cells: tuple = (4, 4, 4)
    g: tuple = (0.0, 0.0, -9.81)
    delta_t: float = 1e-3
    end_time: float = 0.01
    write_interval: float = 0.01
    adjust_time_step: bool = False
    write_control: str = "runTime"
    dem_properties: str = 'deck "DEM/in.liggghts";\ncouplingInterval 1;\n'
    deck: str = ""
    decomposition: tuple = (1, 1, 2)
    water: bool = True
    extra_control: str = ""
    # PCG converges where GAMG stalls on a near-hydrostatic start; GAMG for big meshes
    pressure_solver: str = "solver PCG; preconditioner DIC; tolerance 1e-9; relTol 0;"
    sigma: float = 0.07
    empty_z: bool = False       # 2D: front and back (z) empty, one cell thick
    water_level: float = None   # water below this z (setFields), air above; None: all water
    water_box: tuple = None     # ((lo), (hi)): water inside this box, air elsewhere (setFields)
    max_co: float = 0.5         # maxCo and maxAlphaCo of an adjustable step
    alpha_controls: str = "nAlphaCorr 1; nAlphaSubCycles 1; cAlpha 1; MULESCorr no; nLimiterIter 3;"
    pimple_controls: str = ""   # more PIMPLE keys, e.g. "pressureGuess extrapolate;"
    transport: str = ("water { transportModel Newtonian; nu 1e-06; rho 1000; }\n"
                      "air { transportModel Newtonian; nu 1.48e-05; rho 1; }")
    env: dict = field(default_factory=dict)
    # constant/sceneProperties: None derives it from the case (waterAir; particles DEM
    # when there are demProperties; coupling immersedBoundary when they have an
    # immersedBoundary entry; surfaceTension from sigma; gravity g); "" writes none
    scene: str = None
    # one fluid (pimpleIbDemFoam: kinematic p, no alpha.water) of viscosity nu, density rho
    single_phase: bool = False
    nu: float = 1e-6
    rho: float = 1000.0
    u0: tuple = (0.0, 0.0, 0.0)     # initial velocity (uniform)
    # axes whose two faces are a cyclic pair ("x", "xz", "xyz"); the deck then needs
    # boundary p along them (deck_header(periodic=...))
    cyclic: str = ""
    fv_options: str = ""            # system/fvOptions body (e.g. meanVelocityForce)

    def patches(self):
        """blockMesh's boundary: walls on the faces of the axes that are not cyclic, a
        pair periodicX0 / periodicX1 (and Y, Z) on those that are."""
        faces = {"x": ("(0 4 7 3)", "(1 2 6 5)"), "y": ("(0 1 5 4)", "(3 7 6 2)"),
                 "z": ("(0 3 2 1)", "(4 5 6 7)")}
        walls, pairs = [], []
        for axis, (lo, hi) in faces.items():
            if axis == "z" and self.empty_z:
                continue
            if axis in self.cyclic:
                a = axis.upper()
                pairs.append(f"periodic{a}0 {{ type cyclic; neighbourPatch periodic{a}1; faces ({lo}); }}\n"
                             f"periodic{a}1 {{ type cyclic; neighbourPatch periodic{a}0; faces ({hi}); }}")
            else:
                walls += [lo, hi]
        text = f"walls {{ type wall; faces ({' '.join(walls)}); }}\n" if walls else ""
        return text + "\n".join(pairs)

    def scene_text(self):
        particles = self.dem_properties is not None
        ib = particles and "immersedBoundary" in self.dem_properties
        tension = "" if self.single_phase else f"surfaceTension {'on' if self.sigma > 0 else 'off'};\n"
        return (f"fluid {'singlePhase' if self.single_phase else 'waterAir'};\n"
                f"particles {'DEM' if particles else 'none'};\n"
                f"coupling {'immersedBoundary' if ib else 'none'};\n" + tension
                + "gravity (%r %r %r);\n" % tuple(self.g))

    def write(self):
        r = Path(self.root)
        if r.exists():
            shutil.rmtree(r)
        (lo, hi), (nx, ny, nz) = (self.lo, self.hi), self.cells
        verts = [(lo[0], lo[1], lo[2]), (hi[0], lo[1], lo[2]), (hi[0], hi[1], lo[2]), (lo[0], hi[1], lo[2]),
                 (lo[0], lo[1], hi[2]), (hi[0], lo[1], hi[2]), (hi[0], hi[1], hi[2]), (lo[0], hi[1], hi[2])]
        vtext = " ".join("(%r %r %r)" % v for v in verts)
        empty = "frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }" if self.empty_z else ""
        foam_file(r / "system/blockMeshDict", f"""scale 1;
vertices ({vtext});
blocks (hex (0 1 2 3 4 5 6 7) ({nx} {ny} {nz}) simpleGrading (1 1 1));
boundary ({self.patches()}
{empty});
""")
        app = "pimpleIbDemFoam" if self.single_phase else "interIbDemFoam"
        foam_file(r / "system/controlDict", f"""application {app};
startFrom startTime; startTime 0; stopAt endTime; endTime {self.end_time!r};
deltaT {self.delta_t!r}; writeControl {self.write_control}; writeInterval {self.write_interval!r};
purgeWrite 0; writeFormat ascii; writePrecision 12; writeCompression off;
timeFormat general; timePrecision 12; runTimeModifiable no;
adjustTimeStep {'yes' if self.adjust_time_step else 'no'}; maxCo {self.max_co!r}; maxAlphaCo {self.max_co!r};
maxDeltaT 1;
{self.extra_control}
""")
        foam_file(r / "system/fvSchemes", """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { div(rhoPhi,U) Gauss linearUpwind grad(U); div(phi,alpha) Gauss vanLeer;
  div(phirb,alpha) Gauss linear; div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
        foam_file(r / "system/fvSolution", """solvers {
 "alpha.water.*" { %s
   solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0; }
 "pcorr.*" { solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0; }
 p_rgh { %s }
 p_rghFinal { $p_rgh; relTol 0; }
 U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-9; relTol 0; }
}
PIMPLE { momentumPredictor no; nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0;
  pRefCell 0; pRefValue 0; %s }
""" % (self.alpha_controls, self.pressure_solver, self.pimple_controls))
        px, py, pz = self.decomposition
        foam_file(r / "system/decomposeParDict",
                  f"numberOfSubdomains {px*py*pz};\nmethod simple;\ncoeffs {{ n ({px} {py} {pz}); }}\n")
        foam_file(r / "constant/transportProperties", "phases (water air);\n%s\nsigma %r;\n"
                  % (self.transport, self.sigma))
        box = None
        if self.water_level is not None:
            box = "(-1e3 -1e3 -1e3) (1e3 1e3 %r)" % self.water_level
        if self.water_box is not None:
            box = "(%r %r %r) (%r %r %r)" % (*self.water_box[0], *self.water_box[1])
        if box is not None:
            foam_file(r / "system/setFieldsDict", f"""defaultFieldValues (volScalarFieldValue alpha.water 0);
regions (boxToCell {{ box {box}; fieldValues (volScalarFieldValue alpha.water 1); }});
""")
        foam_file(r / "constant/turbulenceProperties", "simulationType laminar;\n")
        foam_file(r / "constant/g", "dimensions [0 1 -2 0 0 0 0];\nvalue (%r %r %r);\n" % self.g,
                  cls="uniformDimensionedVectorField")
        if self.dem_properties is not None:
            foam_file(r / "constant/demProperties", self.dem_properties)
        scene = self.scene_text() if self.scene is None else self.scene
        if scene:
            foam_file(r / "constant/sceneProperties", scene)
        write_field(r / "0/alpha.water", "volScalarField", [0, 0, 0, 0, 0, 0, 0], 1 if self.water else 0,
                    self.boundary({"type": "zeroGradient"}))
        write_field(r / "0/p_rgh", "volScalarField", [1, -1, -2, 0, 0, 0, 0], 0,
                    self.boundary({"type": "fixedFluxPressure", "value": 0.0}))
        write_field(r / "0/U", "volVectorField", [0, 1, -1, 0, 0, 0, 0], self.u0, self.boundary({"type": "noSlip"}))
        if self.single_phase:
            self._single_phase_files(r)
        if self.fv_options:
            foam_file(r / "system/fvOptions", self.fv_options)
        (r / "DEM").mkdir(exist_ok=True)
        (r / "DEM/in.liggghts").write_text(self.deck)
        return self

    def boundary(self, wall):
        """A field's boundaryField: `wall` on the walls, empty front and back in 2D, cyclic
        on the pairs (a walls entry with no patch is ignored)."""
        out = {"walls": wall}
        if self.empty_z:
            out["frontAndBack"] = {"type": "empty"}
        if self.cyclic:
            out['"periodic.*"'] = {"type": "cyclic"}
        return out

    def _single_phase_files(self, r):
        """pimpleFoam's files in place of interFoam's: kinematic p, no volume fraction."""
        for name in ("0/alpha.water", "0/p_rgh", "system/setFieldsDict"):
            (r / name).unlink(missing_ok=True)
        write_field(r / "0/p", "volScalarField", [0, 2, -2, 0, 0, 0, 0], 0, self.boundary({"type": "zeroGradient"}))
        foam_file(r / "constant/transportProperties",
                  f"transportModel Newtonian;\nnu {self.nu!r};\nrho {self.rho!r};\n")
        foam_file(r / "system/fvSchemes", """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linearUpwind grad(U);
  div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
        foam_file(r / "system/fvSolution", """solvers {
 p { %s }
 pFinal { $p; relTol 0; }
 U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-9; relTol 0; }
 UFinal { $U; }
}
PIMPLE { momentumPredictor yes; nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0;
  pRefCell 0; pRefValue 0; %s }
""" % (self.pressure_solver, self.pimple_controls))


def run(cmd, cwd, env, check=True, timeout=900):
    """Run a command in a case; on an unexpected failure show the end of its output."""
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, errors="replace",
                          timeout=timeout)
    if check and proc.returncode != 0:
        tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-40:])
        raise AssertionError(f"{' '.join(map(str, cmd))} failed in {cwd} ({proc.returncode}):\n{tail}")
    return proc


def mpirun(n):
    return ["mpirun", "-np", str(n)] if n > 1 else []


def run_solver(case: Path, env, nprocs=1, check=True, solver="interIbDemFoam", timeout=900):
    """blockMesh, decomposePar if parallel, then the solver (stopped after timeout seconds;
    None for benchmarks). Returns the solver's process."""
    run(["blockMesh"], case, env)
    if (case / "system/setFieldsDict").is_file():
        run(["setFields"], case, env)
    if nprocs > 1:
        run(["decomposePar", "-force"], case, env)
        return run(mpirun(nprocs) + [solver, "-parallel"], case, env, check=check, timeout=timeout)
    return run([solver], case, env, check=check, timeout=timeout)


def error_lines(proc):
    """Our one-line input errors, from both streams."""
    return [l for l in (proc.stdout + proc.stderr).splitlines() if l.startswith("ekijoka: error:")]
