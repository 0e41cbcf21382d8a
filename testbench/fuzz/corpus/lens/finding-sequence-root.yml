%YAML:1.0
---
- camera_matrix
- 1
