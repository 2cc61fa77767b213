<Task name="k.xml">
<Transfer object="can" robot="0" link="-1"><Conf>0 1</Conf></Transfer>
</Task>
