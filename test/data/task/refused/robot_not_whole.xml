<Task name="k.xml">
<Transfer object="can" robot="1.5" link="14"><Conf>0 1</Conf></Transfer>
</Task>
