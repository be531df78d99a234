%YAML:1.0
---
provenance: "seekbench train recognizer: seed 12345, 1 instances x 2 views, 160x120, categories mug,book, code c7b4b55c245d"
labels:
   - book
   - mug
training_homes:
   []
normal_radius_m: 1.4999999999999999e-02
voxel_m: 4.0000000000000001e-03
crop_px: 48
extent_weight: 5.0000000000000000e-01
vfh: !!opencv-matrix
   rows: 4
   cols: 308
   dt: f
   data: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 7.87401572e-03,
       0., 0., 0., 3.14960629e-02, 1.57480314e-02, 7.87401572e-03,
       1.57480314e-02, 1.57480314e-02, 7.87401572e-03, 7.87401572e-03,
       1.02362216e-01, 7.87