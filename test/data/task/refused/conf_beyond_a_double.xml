<Task name="k.xml"><Transit>
<Conf>0 1e400 1</Conf>
</Transit></Task>
