<Task name="k.xml"><Transit>
<Conf>0 x 1</Conf>
</Transit></Task>
