"""Run by ParaView's pvbatch (test_paraview.py): opens a run's frames.xdmf as a ParaView
user does and prints, as one JSON object, what ParaView sees of it and what its SPH
interpolation filter gives along a line.

    pvbatch paraview_frames.py RUN/frames.xdmf TIME x0,y0,x1,y1,N H FIELD

For each of ParaView's two XDMF readers (Xdmf3ReaderS and the older XDMFReader), the
time steps and, at TIME, every block's point count and point arrays (with their
components). Then, on the older reader's water block at TIME, ParaView's SPH line
interpolator with the Wendland quintic kernel of smoothing length H in 2D: the volume of
each particle is mass / (density volume_fraction), made an array by a Calculator (the
filter takes a density and a mass array); the filter's own sums, FIELD and its Shepard
sum, are printed at each of the N points."""
import json
import sys

from paraview import servermanager
from paraview.simple import (XDMFReader, Xdmf3ReaderS, Calculator, ExtractBlock, MergeBlocks,
                             SPHLineInterpolator)


def blocks(dataset):
    """[(points, {array: components})] of every leaf of a composite dataset."""
    out = []
    it = dataset.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        leaf = it.GetCurrentDataObject()
        pd = leaf.GetPointData()
        arrays = {pd.GetArrayName(i): pd.GetArray(i).GetNumberOfComponents()
                  for i in range(pd.GetNumberOfArrays())}
        out.append({"points": leaf.GetNumberOfPoints(), "arrays": arrays})
        it.GoToNextItem()
    return out


def block_paths(reader, name):
    """The selector of a reader's block `name` at the time it was updated to. The readers
    name a grid that recurs at the k-th time step "name[k]", so its path changes with the
    time; the label keeps the name before the bracket."""
    h = reader.GetDataInformation().DataInformation.GetHierarchy()
    kids = [h.GetChild(0, i) for i in range(h.GetNumberOfChildren(0))]
    return [h.GetNodePath(k) for k in kids if h.GetAttributeOrDefault(k, "label", "").split("[")[0] == name]


def main():
    xdmf, time, line, h, field = sys.argv[1], float(sys.argv[2]), sys.argv[3], float(sys.argv[4]), sys.argv[5]
    x0, y0, x1, y1, n = (float(v) for v in line.split(","))
    result = {}
    legacy = None
    for name, reader in (("Xdmf3ReaderS", lambda: Xdmf3ReaderS(FileName=[xdmf])),
                         ("XDMFReader", lambda: XDMFReader(FileNames=[xdmf]))):
        r = reader()
        r.UpdatePipelineInformation()
        r.UpdatePipeline(time)
        result[name] = {"times": list(r.TimestepValues), "blocks": blocks(servermanager.Fetch(r))}
        legacy = r
    water = MergeBlocks(Input=ExtractBlock(Input=legacy, Selectors=block_paths(legacy, "water")))
    calc = Calculator(Input=water, ResultArrayName="partial_density",
                      Function="density*volume_fraction")
    sph = SPHLineInterpolator(Input=calc, Source="Line", DensityArray="partial_density", MassArray="mass",
                              ComputeShepardSum=1, ShepardSumArrayName="shepard")
    sph.Kernel = "SPHWendlandQuinticKernel"
    sph.Kernel.SpatialStep = h
    sph.Kernel.Dimension = 2
    sph.Source.Point1 = [x0, y0, 0.0]
    sph.Source.Point2 = [x1, y1, 0.0]
    sph.Source.Resolution = int(n) - 1
    sph.UpdatePipeline(time)
    out = servermanager.Fetch(sph)
    pd = out.GetPointData()
    values, shepard = pd.GetArray(field), pd.GetArray("shepard")
    result["sph_line"] = [{"x": out.GetPoint(i)[0], "y": out.GetPoint(i)[1], "sum": values.GetValue(i),
                           "shepard": shepard.GetValue(i)} for i in range(out.GetNumberOfPoints())]
    print("RESULT " + json.dumps(result))


main()
