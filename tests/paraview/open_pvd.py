# Opens a thermosed .pvd in ParaView itself (pvbatch), as a user would, and prints what
# ParaView sees: the time steps, and for every block and time its arrays with their sizes
# and ranges. Exits 1 if the collection does not load, has no time steps, or an expected
# array is missing. Usage: pvbatch tests/paraview/open_pvd.py OUT/CASE.pvd [ARRAY ...]
import sys

try:
    from paraview import servermanager as sm
    from paraview.simple import OpenDataFile, UpdatePipeline
except ImportError:
    print("pvbatch has no paraview Python modules (Debian package python3-paraview)")
    sys.exit(77)

if len(sys.argv) < 2:
    print("usage: pvbatch open_pvd.py FILE.pvd [expected array names ...]")
    sys.exit(2)
path, expected = sys.argv[1], set(sys.argv[2:])
reader = OpenDataFile(path)
if reader is None:
    print(f"{path}: ParaView has no reader for it")
    sys.exit(1)
times = list(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
print(f"{path}: reader {reader.GetXMLName()}, {len(times)} time steps {times[:3]}{' ...' if len(times) > 3 else ''}")
if not times:
    sys.exit(1)
seen = set()
for t in sorted({times[0], times[-1]}):
    UpdatePipeline(time=t, proxy=reader)
    data = sm.Fetch(reader)
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        block = it.GetCurrentDataObject()
        name = f"block {it.GetCurrentFlatIndex()}"
        for attrs, kind in ((block.GetPointData(), "point"), (block.GetCellData(), "cell")):
            for k in range(attrs.GetNumberOfArrays()):
                a = attrs.GetArray(k)
                if a is None:
                    continue
                seen.add(a.GetName())
                lo, hi = a.GetRange(-1) if a.GetNumberOfComponents() > 1 else a.GetRange(0)
                print(f"  t={t:g} {name}: {kind} array {a.GetName()} x{a.GetNumberOfComponents()}, "
                      f"{a.GetNumberOfTuples()} tuples, range [{lo:.6g}, {hi:.6g}]")
        print(f"  t={t:g} {name}: {block.GetClassName()}, {block.GetNumberOfPoints()} points, "
              f"{block.GetNumberOfCells()} cells")
        it.GoToNextItem()
missing = expected - seen
if missing:
    print(f"missing arrays: {sorted(missing)}")
    sys.exit(1)
print("ok")
