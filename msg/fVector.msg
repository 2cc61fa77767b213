float32[] v
