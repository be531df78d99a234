queries.count=2
seeds=0..1
scene.generator=procedural
---
name: x
robot: {camera: {width: 320, height: 240}}
queries: {count: 1}
