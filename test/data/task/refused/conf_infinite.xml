<Task name="k.xml"><Transit>
<Conf>0 INF 1</Conf>
</Transit></Task>
