<Task name="k.xml">
<Transit><Conf>0 1</Conf></Transit>
<Initialstate><Object object="can">0 0 0 0 0 1 0</Object></Initialstate>
</Task>
