// Immersed-boundary forcing of the stage, computed from the explicit
// predictor u~ = u^{k-1} + dt*explicitTerms.  No immersed bodies yet:
// fIbm stays zero and the predictor is not formed.
