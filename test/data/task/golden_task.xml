<?xml version="1.0" encoding="UTF-8"?>
<!-- A task file as the TAMP client writes it, with what a reader must take in its stride:
     comments, spacing, exponents. The C++ reader (kautham_core's task_file) and the Python one
     (flextamp.taskfile) must read it the same: see golden_task.expected. -->
<Task name="kitchen.xml">
  <Initialstate>
    <Object object="redcan"> 0.8 -0.25 0.9 0 0 1 0 </Object>
    <!-- a second object -->
    <Object object="glass_2">1.5e0 2 0.9   0 0 1 1.5707963</Object>
  </Initialstate>
  <Transit>
    <Conf> 0 0 0.0985 0 0 0 1 0.1 0.2 </Conf>
    <Conf>0.01 0 0.0985 0 0 0.0499792 0.99875 0.1 0.25</Conf>
  </Transit>
  <Transfer object="redcan" robot="0" link="14">
    <Conf> 0.01 0 0.0985 0 0 0.0499792 0.99875 0.1 0.25 </Conf>
    <Conf> 0.02 -1e-3 0.0985 0 0 0.0998334 0.995004 0.1 0.3 </Conf>
  </Transfer>
  <Transit>
    <Conf> 0.02 -1e-3 0.0985 0 0 0.0998334 0.995004 0.1 0.3 </Conf>
  </Transit>
</Task>
