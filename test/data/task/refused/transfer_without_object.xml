<Task name="k.xml">
<Transfer robot="0" link="14"><Conf>0 1</Conf></Transfer>
</Task>
