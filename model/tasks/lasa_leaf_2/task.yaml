# LASA handwriting shape Leaf_2, the mean of demonstrations 1-4 (the paper's choice), in
# metres (dataset units read as mm) on a horizontal plane whose target is at `origin`.
# The dataset is read where it lies and never copied into the project.
lasa:
  shape: Leaf_2
  folder: ../../../../shared/data/lasa   # relative to this file; $TANDEM_LASA_DIR overrides it
  demonstrations: [1, 2, 3, 4]
  scale: 0.001                           # m per dataset unit
  origin: [0.5, 0.0, 0.2]                # m: where the dataset's target (0, 0) goes
  rpy: [0.0, 0.0, 0.0]                   # rad: the plane's orientation (x, y of the dataset)
closed: false
capacity: 1000
motion:
  v_th: 0.25
