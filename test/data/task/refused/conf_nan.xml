<Task name="k.xml"><Transit>
<Conf>0 nan 1</Conf>
</Transit></Task>
