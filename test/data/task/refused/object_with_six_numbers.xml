<Task name="k.xml"><Initialstate>
<Object object="can">0.8 0 0.9 0 0 1</Object>
</Initialstate></Task>
