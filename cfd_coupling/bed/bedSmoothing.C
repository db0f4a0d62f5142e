#include "bedSmoothing.H"
#include "fvm.H"

Foam::tmp<Foam::volScalarField> Foam::sinterbed::smoothed(const volScalarField& raw, scalar L)
{
    tmp<volScalarField> tf(new volScalarField("smoothed(" + raw.name() + ")", raw));
    if (L <= 0) return tf;
    volScalarField& f = tf.ref();
    fvScalarMatrix eqn
    (
        fvm::Sp(dimensionedScalar("one", dimless, 1), f)
      - fvm::laplacian(dimensionedScalar("L2", dimArea, L*L), f)
     ==
        raw
    );
    // Solved to round-off: the kept total is the point of the kernel.
    dictionary solverDict;
    solverDict.add("solver", "PCG");
    solverDict.add("preconditioner", "DIC");
    solverDict.add("tolerance", 1e-14);
    solverDict.add("relTol", 0.0);
    eqn.solve(solverDict);
    return tf;
}
