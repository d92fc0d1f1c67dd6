"""Motion data of the demo model and the evaluation: DeepMimic clips (`deepmimic`), BVH
takes (`bvh`) and the evaluation set and skeletons (`make_data`). Imported as `motion.<name>`
with tools/ on `sys.path` (see tools/transmomo_ref/__init__.py)."""
