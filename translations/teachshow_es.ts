<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>QLineEdit</name>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>Cu&amp;t</source>
        <translation>Cor&amp;tar</translation>
    </message>
    <message>
        <source>&amp;Copy</source>
        <translation>&amp;Copiar</translation>
    </message>
    <message>
        <source>&amp;Paste</source>
        <translation>&amp;Pegar</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>Select All</source>
        <translation>Seleccionar todo</translation>
    </message>
</context>
<context>
    <name>QPlatformTheme</name>
    <message>
        <source>OK</source>
        <translation>Aceptar</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Cerrar</translation>
    </message>
    <message>
        <source>&amp;Yes</source>
        <translation>&amp;Sí</translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation>&amp;No</translation>
    </message>
</context>
<context>
    <name>QTabBar</name>
    <message>
        <source>Scroll Left</source>
        <translation>Desplazar a la izquierda</translation>
    </message>
    <message>
        <source>Scroll Right</source>
        <translation>Desplazar a la derecha</translation>
    </message>
</context>
<context>
    <name>QWizard</name>
    <message>
        <source>Commit</source>
        <translation>Confirmar</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Ayuda</translation>
    </message>
</context>
<context>
    <name>teachshow</name>
    <message>
        <source>Teach Me - Show Me</source>
        <translation>Teach Me - Show Me</translation>
    </message>
    <message>
        <source>The program could not start:

%1</source>
        <translation>El programa no ha podido arrancar:

%1</translation>
    </message>
    <message>
        <source>This database is in use by another program: %1 (process %2) on %3, since %4.</source>
        <translation>Otro programa está usando esta base de datos: %1 (proceso %2) en %3, desde %4.</translation>
    </message>
    <message>
        <source>You can look at it read-only: nothing is saved and the house does not run.</source>
        <translation>Puede verla en modo de solo lectura: no se guarda nada y la casa no funciona.</translation>
    </message>
    <message>
        <source>&amp;Open read-only</source>
        <translation>&amp;Abrir en solo lectura</translation>
    </message>
    <message>
        <source>This database belongs to the house &quot;%1&quot;; replace it with &quot;%2&quot;?</source>
        <translation>Esta base de datos pertenece a la casa «%1»; ¿sustituirla por «%2»?</translation>
    </message>
    <message>
        <source>A backup copy of the database is written first. Sensors the new house lacks keep their history but are no longer shown.</source>
        <translation>Primero se escribe una copia de seguridad de la base de datos. Los sensores que la nueva casa no tiene conservan su historial, pero ya no se muestran.</translation>
    </message>
    <message>
        <source>&amp;Replace the house</source>
        <translation>&amp;Sustituir la casa</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>This database is in use by another program.</source>
        <translation>Esta base de datos la está usando otro programa.</translation>
    </message>
</context>
<context>
    <name>ts::Actions</name>
    <message>
        <source>send %1 to %2</source>
        <translation>enviar %1 a %2</translation>
    </message>
    <message>
        <source>there is no outbox to send messages from</source>
        <translation>no hay bandeja de salida desde la que enviar mensajes</translation>
    </message>
    <message>
        <source>go into the %1</source>
        <translation>entrar en %1</translation>
    </message>
    <message>
        <source>go to the %1</source>
        <translation>ir a %1</translation>
    </message>
    <message>
        <source>the robot cannot go to the %1</source>
        <translation>el robot no puede ir a %1</translation>
    </message>
    <message>
        <source>go to where I am</source>
        <translation>ir adonde estoy yo</translation>
    </message>
    <message>
        <source>raise the tray</source>
        <translation>subir la bandeja</translation>
    </message>
    <message>
        <source>lower the tray</source>
        <translation>bajar la bandeja</translation>
    </message>
    <message>
        <source>say %1</source>
        <translation>decir %1</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>count one more in %1</source>
        <translation>sumar uno en %1</translation>
    </message>
    <message>
        <source>remember that %1 is %2</source>
        <translation>recordar que %1 es %2</translation>
    </message>
    <message>
        <source>set %1 to %2</source>
        <translation>cambiar %1 a %2</translation>
    </message>
    <message>
        <source>there is no sensor %1 any more</source>
        <translation>el sensor %1 ya no existe</translation>
    </message>
    <message>
        <source>wait %1</source>
        <translation>esperar %1</translation>
    </message>
    <message>
        <source>not sent again: the same message went to %1 at %2</source>
        <translation>no se envía de nuevo: el mismo mensaje se envió a %1 a las %2</translation>
    </message>
    <message>
        <source>white</source>
        <translation>blanco</translation>
    </message>
    <message>
        <source>yellow</source>
        <translation>amarillo</translation>
    </message>
    <message>
        <source>red</source>
        <translation>rojo</translation>
    </message>
    <message>
        <source>green</source>
        <translation>verde</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>azul</translation>
    </message>
    <message>
        <source>turn the light off</source>
        <translation>apagar la luz</translation>
    </message>
    <message>
        <source>turn the light %1</source>
        <translation>poner la luz en %1</translation>
    </message>
    <message>
        <source>nod</source>
        <translation>asentir con la cabeza</translation>
    </message>
    <message>
        <source>look down</source>
        <translation>mirar hacia abajo</translation>
    </message>
    <message>
        <source>lean back</source>
        <translation>inclinarse hacia atrás</translation>
    </message>
    <message>
        <source>shake the torso</source>
        <translation>sacudir el torso</translation>
    </message>
    <message>
        <source>stand up straight</source>
        <translation>ponerse derecho</translation>
    </message>
    <message>
        <source>ask %1 on the screen (%2)</source>
        <translation>preguntar %1 en la pantalla (%2)</translation>
    </message>
    <message>
        <source>the last step did not work (%1)</source>
        <translation>el último paso no funcionó (%1)</translation>
    </message>
    <message>
        <source>the house changed</source>
        <translation>la casa cambió</translation>
    </message>
    <message>
        <source>the house kept changing while I tried</source>
        <translation>la casa no dejó de cambiar mientras lo intentaba</translation>
    </message>
    <message>
        <source>nothing to do</source>
        <translation>nada que hacer</translation>
    </message>
    <message>
        <source>plan again to %1 (%2): %3</source>
        <translation>planear de nuevo para %1 (%2): %3</translation>
    </message>
    <message>
        <source>plan to %1: %2</source>
        <translation>plan para %1: %2</translation>
    </message>
    <message>
        <source>because %1</source>
        <translation>porque %1</translation>
    </message>
    <message>
        <source>bring me the %1</source>
        <translation>traerme %1</translation>
    </message>
    <message>
        <source>take the %1 to the %2</source>
        <translation>llevar %1 a %2</translation>
    </message>
    <message>
        <source>carry the %1 to the %2</source>
        <translation>llevar %1 a %2</translation>
    </message>
    <message>
        <source>clear the %1 (things go to the %2)</source>
        <translation>recoger %1 (las cosas van a %2)</translation>
    </message>
    <message>
        <source>the plans for fetching and carrying could not be read: %1</source>
        <translation>no se pudieron leer los planes para traer y llevar: %1</translation>
    </message>
    <message>
        <source>this house has no such object</source>
        <translation>esta casa no tiene ese objeto</translation>
    </message>
    <message>
        <source>basic</source>
        <translation>neutra</translation>
    </message>
    <message>
        <source>happy</source>
        <translation>alegre</translation>
    </message>
    <message>
        <source>sad</source>
        <translation>triste</translation>
    </message>
    <message>
        <source>surprised</source>
        <translation>sorprendida</translation>
    </message>
    <message>
        <source>show a %1 face</source>
        <translation>mostrar una cara %1</translation>
    </message>
    <message>
        <source>offer %1 on the screen</source>
        <translation>ofrecer %1 en la pantalla</translation>
    </message>
    <message>
        <source>take %1 off the screen</source>
        <translation>quitar %1 de la pantalla</translation>
    </message>
    <message>
        <source>I do not know how to %1</source>
        <translation>no sé cómo %1</translation>
    </message>
    <message>
        <source>I could not work out how to %1: the plan would be too long</source>
        <translation>no supe cómo %1: el plan sería demasiado largo</translation>
    </message>
    <message>
        <source>there is no way I can %1 now</source>
        <translation>no hay manera de que pueda %1 ahora</translation>
    </message>
    <message>
        <source>pick up the %1 onto the tray</source>
        <translation>poner %1 en la bandeja</translation>
    </message>
    <message>
        <source>put the %1 down here</source>
        <translation>dejar %1 aquí</translation>
    </message>
    <message>
        <source>offer the %1 on the tray</source>
        <translation>ofrecer %1 en la bandeja</translation>
    </message>
    <message>
        <source>ask for the %1 to be put on the tray</source>
        <translation>pedir que pongan %1 en la bandeja</translation>
    </message>
    <message>
        <source>my tray</source>
        <translation>mi bandeja</translation>
    </message>
    <message>
        <source>you</source>
        <translation>usted</translation>
    </message>
    <message>
        <source>I cannot fetch or carry anything: %1</source>
        <translation>No puedo traer ni llevar nada: %1</translation>
    </message>
    <message>
        <source>A planning file was left out: %1</source>
        <translation>Se ha dejado fuera un archivo de planificación: %1</translation>
    </message>
</context>
<context>
    <name>ts::Behaviours</name>
    <message>
        <source>there is no room for another taught sensor (ids %1 to %2 are all used)</source>
        <translation>no queda sitio para otro sensor enseñado (los números del %1 al %2 ya están en uso)</translation>
    </message>
    <message>
        <source>the behaviour needs a name</source>
        <translation>el comportamiento necesita un nombre</translation>
    </message>
    <message>
        <source>there is no step for the robot to do</source>
        <translation>no hay ningún paso que el robot deba hacer</translation>
    </message>
    <message>
        <source>the priority must be between 0 and 1000</source>
        <translation>la prioridad debe estar entre 0 y 1000</translation>
    </message>
    <message>
        <source>there are no words to say</source>
        <translation>no hay palabras que decir</translation>
    </message>
    <message>
        <source>the place %1 is not in this house</source>
        <translation>el lugar %1 no está en esta casa</translation>
    </message>
    <message>
        <source>there is no skill called %1</source>
        <translation>no hay ninguna habilidad llamada %1</translation>
    </message>
    <message>
        <source>there is no behaviour %1</source>
        <translation>no existe el comportamiento %1</translation>
    </message>
    <message>
        <source>there is already a behaviour called %1</source>
        <translation>ya hay un comportamiento llamado %1</translation>
    </message>
    <message>
        <source>the behaviour could not be renamed to %1: %2</source>
        <translation>no se pudo cambiar el nombre del comportamiento a %1: %2</translation>
    </message>
    <message>
        <source>the behaviour %1 cannot be used: %2</source>
        <translation>el comportamiento %1 no se puede usar: %2</translation>
    </message>
    <message>
        <source>a behaviour needs a name</source>
        <translation>un comportamiento necesita un nombre</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be saved: %2</source>
        <translation>no se pudo guardar el comportamiento %1: %2</translation>
    </message>
    <message>
        <source>the action</source>
        <translation>la acción</translation>
    </message>
    <message>
        <source>could not %1</source>
        <translation>no se pudo %1</translation>
    </message>
    <message>
        <source>could not %1: %2</source>
        <translation>no se pudo %1: %2</translation>
    </message>
    <message>
        <source>part of %1</source>
        <translation>parte de %1</translation>
    </message>
    <message>
        <source>skills run each other too deeply (at %1)</source>
        <translation>las habilidades se ejecutan unas a otras demasiadas veces seguidas (en %1)</translation>
    </message>
    <message>
        <source>skip %1</source>
        <translation>omitir %1</translation>
    </message>
    <message>
        <source>%1 does not hold</source>
        <translation>no se cumple que %1</translation>
    </message>
    <message>
        <source>the message to %1 could not be kept: %2</source>
        <translation>no se pudo guardar el mensaje para %1: %2</translation>
    </message>
    <message>
        <source>it was changed, disabled or deleted</source>
        <translation>se cambió, se desactivó o se eliminó</translation>
    </message>
    <message>
        <source>%1 no longer holds</source>
        <translation>ya no se cumple que %1</translation>
    </message>
    <message>
        <source>%1 (priority %2) has a higher priority</source>
        <translation>%1 (prioridad %2) tiene más prioridad</translation>
    </message>
    <message>
        <source>all its actions are done</source>
        <translation>todas sus acciones están hechas</translation>
    </message>
    <message>
        <source>it will try again after %1, at %2 at the earliest</source>
        <translation>lo volverá a intentar pasado %1, no antes de las %2</translation>
    </message>
    <message>
        <source>the skill needs a name</source>
        <translation>la habilidad necesita un nombre</translation>
    </message>
    <message>
        <source>there is no step in the skill %1</source>
        <translation>la habilidad %1 no tiene ningún paso</translation>
    </message>
    <message>
        <source> runs </source>
        <translation> ejecuta </translation>
    </message>
    <message>
        <source>, which runs </source>
        <translation>, que ejecuta </translation>
    </message>
    <message>
        <source>the skill would run itself for ever: %1</source>
        <translation>la habilidad se ejecutaría a sí misma sin fin: %1</translation>
    </message>
    <message>
        <source>the skill %1 is used by %2</source>
        <translation>%2 usa la habilidad %1</translation>
    </message>
    <message>
        <source>Lowers the tray when nothing is on it.</source>
        <translation>Baja la bandeja cuando no hay nada en ella.</translation>
    </message>
    <message>
        <source>Goes to the person and lowers the tray if it is empty.</source>
        <translation>Va hasta la persona y baja la bandeja si está vacía.</translation>
    </message>
    <message>
        <source>Goes to the place %1.</source>
        <translation>Va al lugar %1.</translation>
    </message>
    <message>
        <source>there is no time for the reminder</source>
        <translation>el recordatorio no tiene hora</translation>
    </message>
    <message>
        <source>the time of the reminder is not a time of day</source>
        <translation>la hora del recordatorio no es una hora del día</translation>
    </message>
    <message>
        <source>a reminder cannot be at midnight itself: choose 00:01 or later</source>
        <translation>un recordatorio no puede ser justo a medianoche: elija las 00:01 o más tarde</translation>
    </message>
    <message>
        <source>there are no words for the robot to say</source>
        <translation>no hay palabras para que el robot las diga</translation>
    </message>
    <message>
        <source>the robot can say it again after at most 12 hours</source>
        <translation>el robot puede repetirlo como mucho al cabo de 12 horas</translation>
    </message>
    <message>
        <source>Every day</source>
        <translation>Todos los días</translation>
    </message>
    <message>
        <source>On %1</source>
        <translation>Los %1</translation>
    </message>
    <message>
        <source>(no time)</source>
        <translation>(sin hora)</translation>
    </message>
    <message>
        <source>say %1</source>
        <translation>decir %1</translation>
    </message>
    <message>
        <source>%1 at %2: %3.</source>
        <translation>%1 a las %2: %3.</translation>
    </message>
    <message>
        <source> and </source>
        <translation> y </translation>
    </message>
    <message>
        <source>If I have not answered, say it again after %1.</source>
        <translation>Si no he respondido, decirlo otra vez al cabo de %1.</translation>
    </message>
    <message>
        <source>Re-arms %1 for its next day.</source>
        <translation>Deja %1 preparado para el día siguiente.</translation>
    </message>
    <message>
        <source>Says %1 again when it was not answered.</source>
        <translation>Vuelve a decir %1 cuando no hubo respuesta.</translation>
    </message>
    <message>
        <source>there is no event to react to</source>
        <translation>no hay ningún suceso al que reaccionar</translation>
    </message>
    <message>
        <source>(no event)</source>
        <translation>(sin suceso)</translation>
    </message>
    <message>
        <source> while </source>
        <translation> mientras </translation>
    </message>
    <message>
        <source>Whenever %1: %2.</source>
        <translation>Cada vez que %1: %2.</translation>
    </message>
    <message>
        <source>Once each time it happens.</source>
        <translation>Una sola vez cada vez que ocurre.</translation>
    </message>
    <message>
        <source>there is no condition saying when</source>
        <translation>no hay ninguna condición que diga cuándo</translation>
    </message>
    <message>
        <source>If %1: %2.</source>
        <translation>Si %1: %2.</translation>
    </message>
    <message>
        <source>Once each time this becomes true.</source>
        <translation>Una sola vez cada vez que esto se cumple.</translation>
    </message>
    <message>
        <source>Re-arms %1 once it is over.</source>
        <translation>Deja %1 preparado otra vez cuando ha pasado.</translation>
    </message>
    <message>
        <source>Notices each time it happens, for %1.</source>
        <translation>Detecta cada vez que ocurre, para %1.</translation>
    </message>
    <message>
        <source>Repeats %1 every %2.</source>
        <translation>Repite %1 cada %2.</translation>
    </message>
    <message>
        <source>there is no condition saying what must last</source>
        <translation>no hay ninguna condición que diga qué debe durar</translation>
    </message>
    <message>
        <source>how long it must last is missing</source>
        <translation>falta cuánto tiempo debe durar</translation>
    </message>
    <message>
        <source>how often to repeat cannot be negative</source>
        <translation>la frecuencia de repetición no puede ser negativa</translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation>%1 durante más de %2</translation>
    </message>
    <message>
        <source>, and </source>
        <translation>, y </translation>
    </message>
    <message>
        <source>When %1: %2.</source>
        <translation>Cuando %1: %2.</translation>
    </message>
    <message>
        <source>Again every %1 while it is still so.</source>
        <translation>Otra vez cada %1 mientras siga así.</translation>
    </message>
    <message>
        <source>Once each time.</source>
        <translation>Una sola vez por ocasión.</translation>
    </message>
    <message>
        <source>there is no condition saying when to start reminding</source>
        <translation>no hay ninguna condición que diga cuándo empezar a recordar</translation>
    </message>
    <message>
        <source>there is no condition saying when to stop reminding</source>
        <translation>no hay ninguna condición que diga cuándo dejar de recordar</translation>
    </message>
    <message>
        <source>how often to remind is missing</source>
        <translation>falta cada cuánto recordar</translation>
    </message>
    <message>
        <source>Again every %1 until %2.</source>
        <translation>Otra vez cada %1, hasta que vea que %2.</translation>
    </message>
    <message>
        <source>I do not remember the house as far back as %1.</source>
        <translation>No recuerdo la casa tan atrás como %1.</translation>
    </message>
    <message>
        <source>%1 has not come yet: choose a time before now (%2).</source>
        <translation>%1 todavía no ha llegado: elija una hora anterior a ahora (%2).</translation>
    </message>
    <message>
        <source>it had not done it yet for this occasion</source>
        <translation>todavía no lo había hecho en esta ocasión</translation>
    </message>
    <message>
        <source>it had already done it for this occasion (it does it again once the occasion is over)</source>
        <translation>ya lo había hecho en esta ocasión (lo vuelve a hacer cuando la ocasión ha pasado)</translation>
    </message>
    <message>
        <source>it had already done it for this occasion</source>
        <translation>ya lo había hecho en esta ocasión</translation>
    </message>
    <message>
        <source>At %1 everything it waits for was true, so it could run.</source>
        <translation>A las %1 se cumplía todo lo que espera, así que podía funcionar.</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>At %1 it did not run because: %2.</source>
        <translation>A las %1 no funcionó porque: %2.</translation>
    </message>
    <message>
        <source>At %1 you had not taught me %2 yet.</source>
        <translation>A las %1 usted todavía no me había enseñado %2.</translation>
    </message>
    <message>
        <source>%1 has no behaviour of its own to look at.</source>
        <translation>%1 no tiene un comportamiento propio que mirar.</translation>
    </message>
    <message>
        <source>it was not so that %1</source>
        <translation>no se cumplía: %1</translation>
    </message>
    <message>
        <source>there is no file name to save to</source>
        <translation>no hay ningún nombre de archivo donde guardar</translation>
    </message>
    <message>
        <source>“%1” could not be written (%2). Choose a folder you may write to.</source>
        <translation>«%1» no se pudo escribir (%2). Elija una carpeta en la que pueda escribir.</translation>
    </message>
    <message>
        <source>“%1” could not be written completely (%2); nothing was changed.</source>
        <translation>«%1» no se pudo escribir entero (%2); no se cambió nada.</translation>
    </message>
    <message>
        <source>the behaviour&apos;s name</source>
        <translation>el nombre del comportamiento</translation>
    </message>
    <message>
        <source>the robot cannot go to the %1: it is not a place the robot may stand</source>
        <translation>el robot no puede ir a %1: no es un lugar donde el robot pueda ponerse</translation>
    </message>
    <message>
        <source>the skill&apos;s name</source>
        <translation>el nombre de la habilidad</translation>
    </message>
    <message>
        <source>the days of the reminder must be from Monday to Sunday</source>
        <translation>los días del recordatorio deben ir de lunes a domingo</translation>
    </message>
    <message>
        <source>how long it must last can be at most a year</source>
        <translation>lo que debe durar puede ser como mucho un año</translation>
    </message>
    <message>
        <source>how often to repeat can be at most once a year</source>
        <translation>entre una repetición y la siguiente puede pasar como mucho un año</translation>
    </message>
    <message>
        <source>how often to remind can be at most once a year</source>
        <translation>entre un recordatorio y el siguiente puede pasar como mucho un año</translation>
    </message>
    <message>
        <source>%1 is empty: please type a few words</source>
        <translation>%1 está vacío: escriba unas palabras, por favor</translation>
    </message>
    <message>
        <source>%1 is too long (%2 letters): please use at most %3</source>
        <translation>%1 es demasiado largo (%2 letras): use como máximo %3</translation>
    </message>
    <message>
        <source>%1 has a character that cannot be shown (such as a NUL or a control character): please type it again</source>
        <translation>%1 tiene un carácter que no se puede mostrar (como un NUL o un carácter de control): escríbalo de nuevo, por favor</translation>
    </message>
    <message>
        <source>the words to say are too long (%1 letters): please use at most %2</source>
        <translation>las palabras que decir son demasiado largas (%1 letras): use como máximo %2</translation>
    </message>
    <message>
        <source>the words to say have a character that cannot be said (such as a NUL or a control character): please type them again</source>
        <translation>las palabras que decir tienen un carácter que no se puede decir (como un NUL o un carácter de control): escríbalas de nuevo, por favor</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be made: one of its conditions is missing</source>
        <translation>no se pudo crear el comportamiento %1: falta una de sus condiciones</translation>
    </message>
    <message>
        <source>the behaviour %1 could not be made: one of its steps is missing</source>
        <translation>no se pudo crear el comportamiento %1: falta uno de sus pasos</translation>
    </message>
    <message>
        <source>skills may run other skills at most %1 deep, but %2 … goes %3 deep</source>
        <translation>las habilidades pueden ejecutar otras habilidades como mucho a %1 niveles, pero %2 … llega a %3 niveles</translation>
    </message>
    <message>
        <source>there are two skills called %1</source>
        <translation>hay dos habilidades llamadas %1</translation>
    </message>
    <message>
        <source>%1 has an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override): please type it again</source>
        <translation>%1 tiene un carácter invisible o que invierte la escritura (como un espacio de ancho cero o un cambio forzado de derecha a izquierda): escríbalo de nuevo</translation>
    </message>
    <message>
        <source>the words to say have an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override): please type them again</source>
        <translation>las palabras que decir tienen un carácter invisible o que invierte la escritura (como un espacio de ancho cero o un cambio forzado de derecha a izquierda): escríbalas de nuevo</translation>
    </message>
    <message>
        <source>“%1” is being tested</source>
        <translation>Se está probando «%1»</translation>
    </message>
    <message>
        <source>the sensor %1</source>
        <translation>el sensor %1</translation>
    </message>
    <message>
        <source>the place %1</source>
        <translation>el lugar %1</translation>
    </message>
    <message>
        <source>the room %1</source>
        <translation>la habitación %1</translation>
    </message>
    <message>
        <source>the skill %1</source>
        <translation>la habilidad %1</translation>
    </message>
    <message>
        <source>%1 (used by %2)</source>
        <translation>%1 (usado por %2)</translation>
    </message>
    <message>
        <source>it failed</source>
        <translation>falló</translation>
    </message>
    <message>
        <source>OK, I&apos;ve done it</source>
        <translation>Vale, ya lo he hecho</translation>
    </message>
    <message>
        <source>Not now</source>
        <translation>Ahora no</translation>
    </message>
    <message>
        <source>Does not say %1 again: it was answered “%2”.</source>
        <translation>No vuelve a decir %1: se respondió «%2».</translation>
    </message>
    <message>
        <source>Notes the answer “%1” to %2: it is said again as taught.</source>
        <translation>Anota la respuesta «%1» a %2: se vuelve a decir como se enseñó.</translation>
    </message>
</context>
<context>
    <name>ts::Conditions</name>
    <message>
        <source>“%1”</source>
        <comment>quotation marks around a name or words</comment>
        <translation>«%1»</translation>
    </message>
    <message>
        <source>%1 has been %2 for more than %3</source>
        <translation>%1 lleva más de %3 %2</translation>
    </message>
    <message>
        <source>either %1</source>
        <translation>o bien %1</translation>
    </message>
    <message>
        <source>, or </source>
        <translation>, o bien </translation>
    </message>
    <message>
        <source>%1 is not %2</source>
        <translation>%1 no está %2</translation>
    </message>
    <message>
        <source>it is not so that %1</source>
        <translation>no ocurre esto: %1</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>not %1</source>
        <translation>no %1</translation>
    </message>
    <message>
        <source>above %1</source>
        <translation>por encima de %1</translation>
    </message>
    <message>
        <source>below %1</source>
        <translation>por debajo de %1</translation>
    </message>
    <message>
        <source>%1 is %2</source>
        <translation>%1 está %2</translation>
    </message>
    <message>
        <source>the person</source>
        <translation>la persona</translation>
    </message>
    <message>
        <source>not </source>
        <translation>no </translation>
    </message>
    <message>
        <source>the morning</source>
        <translation>por la mañana</translation>
    </message>
    <message>
        <source>the afternoon</source>
        <translation>por la tarde</translation>
    </message>
    <message>
        <source>the evening</source>
        <translation>al anochecer</translation>
    </message>
    <message>
        <source>night</source>
        <translation>por la noche</translation>
    </message>
    <message>
        <source>it is %1</source>
        <translation>son las %1</translation>
    </message>
    <message>
        <source>it is after %1</source>
        <translation>es después de las %1</translation>
    </message>
    <message>
        <source>it is before %1</source>
        <translation>es antes de las %1</translation>
    </message>
    <message>
        <source>it is between %1 and %2</source>
        <translation>es entre las %1 y las %2</translation>
    </message>
    <message>
        <source>it is %1 (%2 to %3)</source>
        <translation>estamos %1 (de %2 a %3)</translation>
    </message>
    <message>
        <source>it is a %1</source>
        <translation>es %1</translation>
    </message>
    <message>
        <source>it is a %1 or %2</source>
        <translation>es %1 o %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>it is any day from %1</source>
        <translation>es cualquier día a partir del %1</translation>
    </message>
    <message>
        <source>it is one of every %1 days, counting from %2</source>
        <translation>es uno de cada %1 días, contando desde el %2</translation>
    </message>
    <message>
        <source>the robot</source>
        <translation>el robot</translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation>en %1</translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation>junto a %1</translation>
    </message>
    <message>
        <source>the robot&apos;s tray</source>
        <translation>la bandeja del robot</translation>
    </message>
    <message>
        <source>raised</source>
        <comment>the tray</comment>
        <translation>subida</translation>
    </message>
    <message>
        <source>lowered</source>
        <comment>the tray</comment>
        <translation>bajada</translation>
    </message>
    <message>
        <source>full</source>
        <comment>the tray</comment>
        <translation>llena</translation>
    </message>
    <message>
        <source>empty</source>
        <comment>the tray</comment>
        <translation>vacía</translation>
    </message>
    <message>
        <source>%1 was %2 within the last %3</source>
        <translation>%1 estuvo %2 hace menos de %3</translation>
    </message>
    <message>
        <source>nowhere</source>
        <translation>en ningún sitio</translation>
    </message>
    <message>
        <source>on the tray</source>
        <translation>en la bandeja</translation>
    </message>
    <message>
        <source>with the person</source>
        <translation>con la persona</translation>
    </message>
</context>
<context>
    <name>ts::Learning</name>
    <message>
        <source>The saved model is damaged: its sensors do not match its rules.</source>
        <translation>El modelo guardado está dañado: sus sensores no coinciden con sus reglas.</translation>
    </message>
    <message>
        <source>That activity no longer exists.</source>
        <translation>Esa actividad ya no existe.</translation>
    </message>
    <message>
        <source>Nothing has been recorded yet. Please show me &quot;%1&quot; first.</source>
        <translation>Todavía no se ha grabado nada. Muéstreme primero «%1», por favor.</translation>
    </message>
    <message>
        <source>There is no recording of &quot;%1&quot; yet. Please show it to me first.</source>
        <translation>Todavía no hay ninguna grabación de «%1». Muéstremelo primero, por favor.</translation>
    </message>
    <message>
        <source>Everything recorded so far is &quot;%1&quot;, so there is nothing to tell it apart from. Please also record what you are NOT doing, or another activity.</source>
        <translation>Todo lo grabado hasta ahora es «%1», así que no hay nada de lo que distinguirlo. Grabe también lo que NO está haciendo, u otra actividad.</translation>
    </message>
    <message>
        <source>This activity has not been learnt yet.</source>
        <translation>Esta actividad aún no se ha aprendido.</translation>
    </message>
    <message>
        <source>The saved model is damaged and cannot be read; please train it again.</source>
        <translation>El modelo guardado está dañado y no se puede leer; pulse otra vez «Aprenderlo», por favor.</translation>
    </message>
    <message>
        <source>Please give the activity a name, such as &quot;Preparing food&quot;.</source>
        <translation>Ponga un nombre a la actividad, como «Preparando la comida».</translation>
    </message>
    <message>
        <source>There is already an activity called &quot;%1&quot;. Please choose another name.</source>
        <translation>Ya hay una actividad llamada «%1». Elija otro nombre, por favor.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is already the name of a sensor. Please choose another name.</source>
        <translation>«%1» ya es el nombre de un sensor. Elija otro nombre, por favor.</translation>
    </message>
    <message>
        <source>The activity to put &quot;%1&quot; inside no longer exists.</source>
        <translation>Ya no existe la actividad dentro de la que iba «%1».</translation>
    </message>
    <message>
        <source>Activities can be nested only three levels deep; &quot;%1&quot; would be a fourth level.</source>
        <translation>Las actividades solo pueden ir una dentro de otra hasta tres niveles; «%1» sería un cuarto nivel.</translation>
    </message>
    <message>
        <source>There is no room for another activity; please delete one you no longer need.</source>
        <translation>No queda sitio para otra actividad; elimine alguna que ya no necesite, por favor.</translation>
    </message>
    <message>
        <source>A recording is already running; finish it first.</source>
        <translation>Ya hay una grabación en curso; termínela primero.</translation>
    </message>
    <message>
        <source>What I am not doing</source>
        <translation>Lo que no estoy haciendo</translation>
    </message>
    <message>
        <source>Start showing me the main activity first.</source>
        <translation>Empiece primero a mostrarme la actividad principal.</translation>
    </message>
    <message>
        <source>A recording of what you are not doing cannot have a sub-activity.</source>
        <translation>Una grabación de lo que no está haciendo no puede tener otra actividad dentro.</translation>
    </message>
    <message>
        <source>There is already an activity called &quot;%1&quot; that is not part of &quot;%2&quot;. Please choose another name.</source>
        <translation>Ya hay una actividad llamada «%1» que no forma parte de «%2». Elija otro nombre, por favor.</translation>
    </message>
    <message>
        <source>Nothing is being recorded.</source>
        <translation>No se está grabando nada.</translation>
    </message>
    <message>
        <source>Nothing was recorded: the recording ended before any moment was stored. Please start again and carry on for a little while.</source>
        <translation>No se grabó nada: la grabación terminó antes de guardar ningún momento. Empiece otra vez y continúe un ratito.</translation>
    </message>
    <message>
        <source>Please give the recording a name.</source>
        <translation>Ponga un nombre a la grabación, por favor.</translation>
    </message>
    <message>
        <source>That recording no longer exists.</source>
        <translation>Esa grabación ya no existe.</translation>
    </message>
    <message>
        <source>This recording is still running; finish it first.</source>
        <translation>Esta grabación sigue en curso; termínela primero.</translation>
    </message>
    <message>
        <source>ALWAYS %1 [%2%]</source>
        <comment>a rule without conditions</comment>
        <translation>SIEMPRE %1 [%2 %]</translation>
    </message>
    <message>
        <source>IF %1 THEN %2 [%3%]</source>
        <comment>a learnt rule</comment>
        <translation>SI %1 ENTONCES %2 [%3 %]</translation>
    </message>
    <message>
        <source> AND </source>
        <comment>between the conditions of a rule</comment>
        <translation> Y </translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation>Ese nombre es demasiado largo (%1 letras). Use unas pocas palabras, %2 letras como máximo.</translation>
    </message>
    <message>
        <source>That name has a character that cannot be shown (such as a NUL or a control character). Please type it again.</source>
        <translation>Ese nombre tiene un carácter que no se puede mostrar (como un NUL o un carácter de control). Escríbalo de nuevo, por favor.</translation>
    </message>
    <message>
        <source>That name has an invisible character or one that turns the writing around (such as a zero-width space or a right-to-left override). Please type it again.</source>
        <translation>Ese nombre tiene un carácter invisible o que invierte la escritura (como un espacio de ancho cero o un cambio forzado de derecha a izquierda). Escríbalo de nuevo.</translation>
    </message>
    <message>
        <source>not %1</source>
        <comment>the other class of an activity&apos;s model: not that activity</comment>
        <translation>no %1</translation>
    </message>
    <message>
        <source>OTHERWISE %1 [%2%]</source>
        <comment>when no learnt rule fits</comment>
        <translation>SI NO, %1 [%2 %]</translation>
    </message>
    <message>
        <source>The check was stopped.</source>
        <translation>La comprobación se ha detenido.</translation>
    </message>
    <message>
        <source>“%1”: I cannot tell yet how well I recognise it. Please show it to me once more: then I can check myself on one demonstration while learning from the others.</source>
        <translation>«%1»: todavía no puedo decir si lo reconozco bien. Muéstremelo una vez más: así podré comprobarme con una demostración mientras aprendo de las demás.</translation>
    </message>
    <message>
        <source>I recognised it every time on what you showed me.</source>
        <translation>Lo reconocí todas las veces en lo que me mostró.</translation>
    </message>
    <message>
        <source>I did not recognise it on what you showed me. Please show me more of it.</source>
        <translation>No lo reconocí en lo que me mostró. Por favor, muéstreme más.</translation>
    </message>
    <message>
        <source>I hardly ever recognised it on what you showed me. Please show me more of it.</source>
        <translation>Casi nunca lo reconocí en lo que me mostró. Por favor, muéstreme más.</translation>
    </message>
    <message>
        <source>I recognised it nearly every time on what you showed me.</source>
        <translation>Lo reconocí casi todas las veces en lo que me mostró.</translation>
    </message>
    <message>
        <source>I recognised it 1 time in 10 on what you showed me.</source>
        <translation>Lo reconocí 1 vez de cada 10 en lo que me mostró.</translation>
    </message>
    <message>
        <source>I recognised it %1 times in 10 on what you showed me.</source>
        <translation>Lo reconocí %1 veces de cada 10 en lo que me mostró.</translation>
    </message>
    <message>
        <source>I often confuse it with “%1”.</source>
        <translation>A menudo lo confundo con «%1».</translation>
    </message>
    <message>
        <source>I also thought it was happening 1 time in 10 when you were doing something else.</source>
        <translation>También creí 1 vez de cada 10 que estaba ocurriendo cuando usted hacía otra cosa.</translation>
    </message>
    <message>
        <source>I also thought it was happening %1 times in 10 when you were doing something else.</source>
        <translation>También creí %1 veces de cada 10 que estaba ocurriendo cuando usted hacía otra cosa.</translation>
    </message>
    <message>
        <source>“%1”: %2</source>
        <translation>«%1»: %2</translation>
    </message>
</context>
<context>
    <name>ts::Planning</name>
    <message>
        <source>I was already at the ?destination</source>
        <translation>ya estaba en ?destination</translation>
    </message>
    <message>
        <source>my arm cannot pick up the ?object, and you are beside it</source>
        <translation>mi brazo no puede coger ?object y usted está al lado</translation>
    </message>
    <message>
        <source>my arm cannot pick up the ?object, and you are in the room where it is</source>
        <translation>mi brazo no puede coger ?object y usted está en la misma habitación</translation>
    </message>
    <message>
        <source>my arm cannot put the ?object down, so you take it from my tray at the ?destination</source>
        <translation>mi brazo no puede dejar ?object: usted toma ?object de mi bandeja en ?destination</translation>
    </message>
    <message>
        <source>my tray was full</source>
        <translation>mi bandeja estaba llena</translation>
    </message>
    <message>
        <source>nothing I can pick up is left at the ?surface</source>
        <translation>no queda nada que pueda coger en ?surface</translation>
    </message>
    <message>
        <source>the ?object can wait for you at the ?table</source>
        <translation>?object puede esperarle en ?table</translation>
    </message>
    <message>
        <source>the ?object goes to the ?destination</source>
        <translation>?object va a ?destination</translation>
    </message>
    <message>
        <source>the ?object is already at the ?destination</source>
        <translation>?object ya está en ?destination</translation>
    </message>
    <message>
        <source>the ?object is to be carried to the ?table on my tray</source>
        <translation>hay que llevar ?object a ?table en mi bandeja</translation>
    </message>
    <message>
        <source>the ?object was already on my tray</source>
        <translation>?object ya estaba en mi bandeja</translation>
    </message>
    <message>
        <source>the ?object was at the ?place</source>
        <translation>?object estaba en ?place</translation>
    </message>
    <message>
        <source>the ?object was here at the ?place</source>
        <translation>?object estaba aquí, en ?place</translation>
    </message>
    <message>
        <source>the ?object was on my tray</source>
        <translation>?object estaba en mi bandeja</translation>
    </message>
    <message>
        <source>the ?object was still at the ?surface</source>
        <translation>?object seguía en ?surface</translation>
    </message>
    <message>
        <source>you already have the ?object</source>
        <translation>usted ya tiene ?object</translation>
    </message>
    <message>
        <source>you asked for the ?object and you are here</source>
        <translation>usted pidió ?object y está aquí</translation>
    </message>
    <message>
        <source>you asked for the ?object at the ?destination</source>
        <translation>usted pidió ?object en ?destination</translation>
    </message>
    <message>
        <source>you asked for the ?object</source>
        <translation>usted pidió ?object</translation>
    </message>
    <message>
        <source>I cannot carry the ?object to the ?table</source>
        <translation>no puedo llevar ?object a ?table</translation>
    </message>
    <message>
        <source>I cannot clear the ?surface</source>
        <translation>no puedo recoger ?surface</translation>
    </message>
    <message>
        <source>I cannot hand you the ?object</source>
        <translation>no puedo darle ?object</translation>
    </message>
    <message>
        <source>I cannot put the ?object at the ?destination</source>
        <translation>no puedo dejar ?object en ?destination</translation>
    </message>
    <message>
        <source>I cannot take the ?object to the ?destination</source>
        <translation>no puedo llevar ?object a ?destination</translation>
    </message>
    <message>
        <source>the ?object is not anywhere I can reach</source>
        <translation>?object no está en ningún sitio al que yo pueda llegar</translation>
    </message>
</context>
<context>
    <name>ts::Simulation</name>
    <message>
        <source>Sensor %1 is not something that can be switched.</source>
        <translation>El sensor %1 no es algo que se pueda encender o apagar.</translation>
    </message>
    <message>
        <source>standing</source>
        <translation>de pie</translation>
    </message>
    <message>
        <source>walking</source>
        <translation>andando</translation>
    </message>
    <message>
        <source>sitting</source>
        <translation>sentado</translation>
    </message>
    <message>
        <source>lying down</source>
        <translation>tumbado</translation>
    </message>
    <message>
        <source>The person cannot get to %1: it is inside a wall or furniture.</source>
        <translation>La persona no puede llegar a %1: está dentro de una pared o de un mueble.</translation>
    </message>
    <message>
        <source>The person cannot get to %1 from where they are.</source>
        <translation>La persona no puede llegar a %1 desde donde está.</translation>
    </message>
    <message>
        <source>A new movement replaced it.</source>
        <translation>Lo sustituyó un movimiento nuevo.</translation>
    </message>
    <message>
        <source>A new tray command replaced it.</source>
        <translation>Lo sustituyó una nueva orden para la bandeja.</translation>
    </message>
    <message>
        <source>The robot started saying something else.</source>
        <translation>El robot empezó a decir otra cosa.</translation>
    </message>
    <message>
        <source>There is nothing to say.</source>
        <translation>No hay nada que decir.</translation>
    </message>
    <message>
        <source>There is no such command.</source>
        <translation>No existe esa orden.</translation>
    </message>
    <message>
        <source>It was cancelled.</source>
        <translation>Se canceló.</translation>
    </message>
    <message>
        <source>There is no place %1 in this house.</source>
        <translation>En esta casa no hay ningún lugar %1.</translation>
    </message>
    <message>
        <source>The robot cannot go to “%1”: it is a place for the person only.</source>
        <translation>El robot no puede ir a «%1»: es un lugar solo para la persona.</translation>
    </message>
    <message>
        <source>the person</source>
        <translation>la persona</translation>
    </message>
    <message>
        <source>The robot could not reach %1 in time: the way was blocked.</source>
        <translation>El robot no pudo llegar a tiempo hasta %1: el camino estaba bloqueado.</translation>
    </message>
    <message>
        <source>The robot could not reach %1 in time.</source>
        <translation>El robot no pudo llegar a tiempo hasta %1.</translation>
    </message>
    <message>
        <source>it is too close to furniture or a wall for the robot to stand there</source>
        <translation>está demasiado cerca de un mueble o de una pared para que el robot se ponga allí</translation>
    </message>
    <message>
        <source>the robot is stuck where it is</source>
        <translation>el robot se ha quedado atascado donde está</translation>
    </message>
    <message>
        <source>there is no way there wide enough for the robot</source>
        <translation>no hay ningún camino hasta allí lo bastante ancho para el robot</translation>
    </message>
    <message>
        <source>The robot cannot reach %1: %2.</source>
        <translation>El robot no puede llegar hasta %1: %2.</translation>
    </message>
    <message>
        <source>Speaking</source>
        <translation>Hablando</translation>
    </message>
    <message>
        <source>Waiting for something to do</source>
        <translation>Esperando algo que hacer</translation>
    </message>
    <message>
        <source>Waiting: the way to %1 is blocked</source>
        <translation>Esperando: el camino a %1 está bloqueado</translation>
    </message>
    <message>
        <source>Turning to face the person</source>
        <translation>Girándose hacia la persona</translation>
    </message>
    <message>
        <source>Arriving at %1</source>
        <translation>Llegando a %1</translation>
    </message>
    <message>
        <source>Coming to the person</source>
        <translation>Yendo hacia la persona</translation>
    </message>
    <message>
        <source>Going to %1</source>
        <translation>Yendo a %1</translation>
    </message>
    <message>
        <source>There is nothing to switch there.</source>
        <translation>Ahí no hay nada que encender o apagar.</translation>
    </message>
    <message>
        <source>This robot cannot ask questions.</source>
        <translation>Este robot no puede hacer preguntas.</translation>
    </message>
    <message>
        <source>The robot started another movement.</source>
        <translation>El robot empezó otro movimiento.</translation>
    </message>
    <message>
        <source>The robot asked something else.</source>
        <translation>El robot preguntó otra cosa.</translation>
    </message>
    <message>
        <source>This is not a signal.</source>
        <translation>Esto no es una señal.</translation>
    </message>
    <message>
        <source>The robot is not asking anything.</source>
        <translation>El robot no está preguntando nada.</translation>
    </message>
    <message>
        <source>There is no answer %1: the robot offers %2.</source>
        <translation>No hay respuesta %1: el robot ofrece %2.</translation>
    </message>
    <message>
        <source>This is the real house: I only show its things. Switch the %1 itself.</source>
        <translation>Esta es la casa real: solo muestro sus cosas. Encienda o apague %1 usted mismo.</translation>
    </message>
    <message>
        <source>This is the real house: the person is not simulated, so I cannot sit them down.</source>
        <translation>Esta es la casa real: la persona no está simulada, así que no puedo sentarla.</translation>
    </message>
    <message>
        <source>This is the real house: the person is not simulated, so I cannot walk them.</source>
        <translation>Esta es la casa real: la persona no está simulada, así que no puedo hacerla caminar.</translation>
    </message>
    <message>
        <source>it is on my tray</source>
        <translation>está en mi bandeja</translation>
    </message>
    <message>
        <source>you have it</source>
        <translation>lo tiene usted</translation>
    </message>
    <message>
        <source>it is at the %1</source>
        <translation>está en %1</translation>
    </message>
    <message>
        <source>nobody knows where it is</source>
        <translation>nadie sabe dónde está</translation>
    </message>
    <message>
        <source>there is no such object in the house</source>
        <translation>no hay tal objeto en la casa</translation>
    </message>
    <message>
        <source>my arm cannot pick up the %1</source>
        <translation>mi brazo no puede coger %1</translation>
    </message>
    <message>
        <source>the %1 is not here: %2</source>
        <translation>%1 no está aquí: %2</translation>
    </message>
    <message>
        <source>my tray is full</source>
        <translation>mi bandeja está llena</translation>
    </message>
    <message>
        <source>the %1 is not on my tray</source>
        <translation>%1 no está en mi bandeja</translation>
    </message>
    <message>
        <source>I am not at a place where I can put it down</source>
        <translation>no estoy en un lugar donde pueda dejarlo</translation>
    </message>
    <message>
        <source>my arm cannot lift the %1 off the tray</source>
        <translation>mi brazo no puede quitar %1 de la bandeja</translation>
    </message>
    <message>
        <source>Here is the %1.</source>
        <translation>Aquí tiene %1.</translation>
    </message>
    <message>
        <source>Please put the %1 on my tray.</source>
        <translation>Por favor, ponga %1 en mi bandeja.</translation>
    </message>
    <message>
        <source>you did not take the %1</source>
        <translation>no ha cogido %1</translation>
    </message>
    <message>
        <source>nobody put the %1 on my tray</source>
        <translation>nadie puso %1 en mi bandeja</translation>
    </message>
    <message>
        <source>there is no object %1 in the house</source>
        <translation>no hay ningún objeto %1 en la casa</translation>
    </message>
    <message>
        <source>you already hold the %1</source>
        <translation>ya tiene %1</translation>
    </message>
    <message>
        <source>the robot&apos;s tray is full</source>
        <translation>la bandeja del robot está llena</translation>
    </message>
    <message>
        <source>there is no place %1 in the house</source>
        <translation>no hay ningún lugar %1 en la casa</translation>
    </message>
    <message>
        <source>On my screen:</source>
        <translation>En mi pantalla:</translation>
    </message>
    <message>
        <source>%1 is not holding anything.</source>
        <translation>%1 no sostiene nada.</translation>
    </message>
    <message>
        <source>Things can be put down on a table, a worktop, a desk or a shelf.</source>
        <translation>Las cosas se pueden dejar en una mesa, una encimera, un escritorio o un estante.</translation>
    </message>
    <message>
        <source>This robot has no arm for objects.</source>
        <translation>Este robot no tiene brazo para objetos.</translation>
    </message>
</context>
<context>
    <name>ts::Skills</name>
    <message>
        <source>come to me</source>
        <translation>venir a mi lado</translation>
    </message>
    <message>
        <source>lower the tray if it is empty</source>
        <translation>bajar la bandeja si está vacía</translation>
    </message>
</context>
<context>
    <name>ts::Store</name>
    <message>
        <source>removing the oldest pictures of the history</source>
        <translation>borrar las imágenes más antiguas del historial</translation>
    </message>
    <message>
        <source>noting whether the message to %1 was delivered</source>
        <translation>anotar si el mensaje a %1 se entregó</translation>
    </message>
    <message>
        <source>writing the history</source>
        <translation>escribir el historial</translation>
    </message>
    <message>
        <source>removing an activity made for a recording that did not start</source>
        <translation>borrar una actividad creada para una grabación que no empezó</translation>
    </message>
    <message>
        <source>removing an empty recording</source>
        <translation>borrar una grabación vacía</translation>
    </message>
    <message>
        <source>removing an activity made for an empty recording</source>
        <translation>borrar una actividad creada para una grabación vacía</translation>
    </message>
    <message>
        <source>recording what the person shows</source>
        <translation>grabar lo que la persona muestra</translation>
    </message>
    <message>
        <source>saving sensor %1</source>
        <translation>guardar el sensor %1</translation>
    </message>
    <message>
        <source>loading the behaviours again</source>
        <translation>volver a cargar los comportamientos</translation>
    </message>
    <message>
        <source>saving the house&apos;s time</source>
        <translation>guardar la hora de la casa</translation>
    </message>
    <message>
        <source>recognising the activities</source>
        <translation>reconocer las actividades</translation>
    </message>
    <message>
        <source>preparing the database</source>
        <translation>preparar la base de datos</translation>
    </message>
    <message>
        <source>undoing a change that failed</source>
        <translation>deshacer un cambio que falló</translation>
    </message>
    <message>
        <source>thinning the old sensor log</source>
        <translation>aligerar el registro antiguo de sensores</translation>
    </message>
    <message>
        <source>saving the sensor changes that waited for a busy database</source>
        <translation>guardar los cambios de sensores que esperaban a una base de datos ocupada</translation>
    </message>
    <message>
        <source>reading the sensors again after a change was undone</source>
        <translation>volver a leer los sensores después de deshacer un cambio</translation>
    </message>
    <message>
        <source>switching off the appliances whose time is up</source>
        <translation>apagar los aparatos cuyo tiempo ha terminado</translation>
    </message>
    <message>
        <source>The house&apos;s places could not be read: %1</source>
        <translation>No se pudieron leer los lugares de la casa: %1</translation>
    </message>
    <message>
        <source>The house&apos;s sensors could not be read: %1</source>
        <translation>No se pudieron leer los sensores de la casa: %1</translation>
    </message>
    <message>
        <source>sending sensor %1 to the home&apos;s broker</source>
        <translation>envío del sensor %1 al servidor MQTT de la casa</translation>
    </message>
    <message>
        <source>telling the home&apos;s broker that the house is going offline</source>
        <translation>aviso al servidor MQTT de que la casa se desconecta</translation>
    </message>
    <message>
        <source>telling the home&apos;s broker that the house is online</source>
        <translation>aviso al servidor MQTT de que la casa está conectada</translation>
    </message>
    <message>
        <source>telling the robot to stop</source>
        <translation>orden al robot de detenerse</translation>
    </message>
    <message>
        <source>passing on the robot&apos;s command</source>
        <translation>transmisión de la orden del robot</translation>
    </message>
</context>
<context>
    <name>ts::Time</name>
    <message>
        <source>Monday</source>
        <translation>lunes</translation>
    </message>
    <message>
        <source>Tuesday</source>
        <translation>martes</translation>
    </message>
    <message>
        <source>Wednesday</source>
        <translation>miércoles</translation>
    </message>
    <message>
        <source>Thursday</source>
        <translation>jueves</translation>
    </message>
    <message>
        <source>Friday</source>
        <translation>viernes</translation>
    </message>
    <message>
        <source>Saturday</source>
        <translation>sábado</translation>
    </message>
    <message>
        <source>Sunday</source>
        <translation>domingo</translation>
    </message>
    <message>
        <source>Mondays</source>
        <translation>lunes</translation>
    </message>
    <message>
        <source>Tuesdays</source>
        <translation>martes</translation>
    </message>
    <message>
        <source>Wednesdays</source>
        <translation>miércoles</translation>
    </message>
    <message>
        <source>Thursdays</source>
        <translation>jueves</translation>
    </message>
    <message>
        <source>Fridays</source>
        <translation>viernes</translation>
    </message>
    <message>
        <source>Saturdays</source>
        <translation>sábados</translation>
    </message>
    <message>
        <source>Sundays</source>
        <translation>domingos</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 y %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>1 second</source>
        <translation>1 segundo</translation>
    </message>
    <message>
        <source>%1 seconds</source>
        <translation>%1 segundos</translation>
    </message>
    <message>
        <source>1 minute</source>
        <translation>1 minuto</translation>
    </message>
    <message>
        <source>%1 minutes</source>
        <translation>%1 minutos</translation>
    </message>
    <message>
        <source>1 hour</source>
        <translation>1 hora</translation>
    </message>
    <message>
        <source>%1 hours</source>
        <translation>%1 horas</translation>
    </message>
    <message>
        <source>1 day</source>
        <translation>1 día</translation>
    </message>
    <message>
        <source>%1 days</source>
        <translation>%1 días</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <comment>hours and minutes: 2 hours 30 minutes</comment>
        <translation>%1 y %2</translation>
    </message>
    <message>
        <source>This house was last run until %1, later than the start, %2: time has moved backwards, so what happened after %2 is ignored.</source>
        <translation>Esta casa funcionó por última vez hasta %1, más tarde que el comienzo, %2: el tiempo ha retrocedido, así que se ignora lo que pasó después de %2.</translation>
    </message>
</context>
<context>
    <name>ts::Values</name>
    <message>
        <source>On</source>
        <translation>encendido</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>apagado</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>abierto</translation>
    </message>
    <message>
        <source>Closed</source>
        <translation>cerrado</translation>
    </message>
    <message>
        <source>Occupied</source>
        <translation>ocupado</translation>
    </message>
    <message>
        <source>Free</source>
        <translation>libre</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>funcionando</translation>
    </message>
    <message>
        <source>Flushing</source>
        <translation>descargando</translation>
    </message>
    <message>
        <source>Ringing</source>
        <translation>sonando</translation>
    </message>
    <message>
        <source>Raised</source>
        <translation>subida</translation>
    </message>
    <message>
        <source>Lowered</source>
        <translation>bajada</translation>
    </message>
    <message>
        <source>Full</source>
        <translation>llena</translation>
    </message>
    <message>
        <source>Empty</source>
        <translation>vacía</translation>
    </message>
    <message>
        <source>Yes</source>
        <translation>sí</translation>
    </message>
    <message>
        <source>No</source>
        <translation>no</translation>
    </message>
    <message>
        <source>True</source>
        <translation>verdadero</translation>
    </message>
    <message>
        <source>False</source>
        <translation>falso</translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourFiles</name>
    <message>
        <source>The behaviours could not be exported: %1</source>
        <translation>No se pudieron exportar los comportamientos: %1</translation>
    </message>
    <message>
        <source>The behaviours could not be written to %1: %2</source>
        <translation>No se pudieron escribir los comportamientos en %1: %2</translation>
    </message>
    <message>
        <source>The behaviours were saved in %1.</source>
        <translation>Los comportamientos se guardaron en %1.</translation>
    </message>
    <message>
        <source>Nothing was imported: %1</source>
        <translation>No se importó nada: %1</translation>
    </message>
    <message>
        <source>Nothing was imported: this house lacks what these behaviours use:
%1</source>
        <translation>No se importó nada: a esta casa le falta lo que usan estos comportamientos:
%1</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n behaviour(s) and skill(s) from %1.</source>
        <translation>
            <numerusform>Se importó %n comportamiento o habilidad de %1.</numerusform>
            <numerusform>Se importaron %n comportamientos y habilidades de %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourListModel</name>
    <message>
        <source>On: I do this. Click to switch it off.</source>
        <translation>Activado: lo hago. Haga clic para desactivarlo.</translation>
    </message>
    <message>
        <source>Off: I do not do this now. Click to switch it on.</source>
        <translation>Desactivado: ahora no lo hago. Haga clic para activarlo.</translation>
    </message>
    <message>
        <source>on</source>
        <translation>activado</translation>
    </message>
    <message>
        <source>off</source>
        <translation>desactivado</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Activo</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>What I do</source>
        <translation>Lo que hago</translation>
    </message>
    <message>
        <source>I cannot use this behaviour any more: %1</source>
        <translation>Ya no puedo usar este comportamiento: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::BehaviourPanel</name>
    <message>
        <source>What I was taught</source>
        <translation>Lo que me enseñó</translation>
    </message>
    <message>
        <source>I have not been taught anything yet. Press “Teach me something new” to start.</source>
        <translation>Todavía no me ha enseñado nada. Pulse «Enséñeme algo nuevo» para empezar.</translation>
    </message>
    <message>
        <source>&amp;Change it</source>
        <translation>Cam&amp;biarlo</translation>
    </message>
    <message>
        <source>Open the selected behaviour in Teach Me to change it</source>
        <translation>Abre el comportamiento elegido en «Enséñeme algo nuevo» para cambiarlo</translation>
    </message>
    <message>
        <source>&amp;Test it now</source>
        <translation>Probar&amp;lo ahora</translation>
    </message>
    <message>
        <source>I do the selected behaviour now, in the house, so you can watch</source>
        <translation>Hago ahora el comportamiento elegido, en la casa, para que usted lo vea</translation>
    </message>
    <message>
        <source>&amp;Forget it</source>
        <translation>&amp;Olvidarlo</translation>
    </message>
    <message>
        <source>I stop doing the selected behaviour and forget it</source>
        <translation>Dejo de hacer el comportamiento elegido y lo olvido</translation>
    </message>
    <message>
        <source>Forget it?</source>
        <translation>¿Olvidarlo?</translation>
    </message>
    <message>
        <source>Shall I forget “%1”? I will stop doing it, and it cannot be brought back.</source>
        <translation>¿Olvido «%1»? Dejaré de hacerlo y no se podrá recuperar.</translation>
    </message>
    <message>
        <source>I have forgotten “%1”.</source>
        <translation>He olvidado «%1».</translation>
    </message>
    <message>
        <source>Watch the house: I am doing “%1” now.</source>
        <translation>Mire la casa: ahora estoy haciendo «%1».</translation>
    </message>
    <message>
        <source>Only when you tell me (s&amp;kills):</source>
        <translation>Solo cuando usted me lo diga (&amp;habilidades):</translation>
    </message>
    <message>
        <source>What I do only when you tell me</source>
        <translation>Lo que hago solo cuando usted me lo dice</translation>
    </message>
    <message>
        <source>D&amp;o it now</source>
        <translation>Hacerlo a&amp;hora</translation>
    </message>
    <message>
        <source>I do the selected skill now, in the house, so you can watch</source>
        <translation>Hago ahora la habilidad elegida, en la casa, para que usted pueda mirar</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, luego </translation>
    </message>
    <message>
        <source>First choose, in the list, what I should do.</source>
        <translation>Elija primero en la lista lo que debo hacer.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConditionListModel</name>
    <message>
        <source>or %1</source>
        <translation>o %1</translation>
    </message>
    <message>
        <source>and %1</source>
        <translation>y %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConfidenceBar</name>
    <message>
        <source>not learnt yet</source>
        <translation>aún no aprendido</translation>
    </message>
    <message>
        <source>%1 %: yes, I think you are doing this</source>
        <translation>%1 %: sí, creo que está haciendo esto</translation>
    </message>
    <message>
        <source>%1 %: I do not think you are doing this</source>
        <translation>%1 %: no creo que esté haciendo esto</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
</context>
<context>
    <name>ts::gui::ConfidenceChart</name>
    <message>
        <source>How sure I was over the last minutes</source>
        <translation>Lo seguro que estaba en los últimos minutos</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>1 minute ago</source>
        <translation>hace 1 minuto</translation>
    </message>
    <message>
        <source>%1 minutes ago</source>
        <translation>hace %1 minutos</translation>
    </message>
    <message>
        <source>now</source>
        <translation>ahora</translation>
    </message>
</context>
<context>
    <name>ts::gui::DiaryPanel</name>
    <message>
        <source>At this time (a reminder)</source>
        <translation>A esta hora (un recordatorio)</translation>
    </message>
    <message>
        <source>After this time</source>
        <translation>Después de esta hora</translation>
    </message>
    <message>
        <source>Before this time</source>
        <translation>Antes de esta hora</translation>
    </message>
    <message>
        <source>Between two times</source>
        <translation>Entre dos horas</translation>
    </message>
    <message>
        <source>In the morning</source>
        <translation>Por la mañana</translation>
    </message>
    <message>
        <source>In the afternoon</source>
        <translation>Por la tarde</translation>
    </message>
    <message>
        <source>In the evening</source>
        <translation>Al anochecer</translation>
    </message>
    <message>
        <source>At night</source>
        <translation>Por la noche</translation>
    </message>
    <message>
        <source>Only on some days</source>
        <translation>Solo algunos días</translation>
    </message>
    <message>
        <source>for example 17:00 or 5pm</source>
        <translation>por ejemplo 17:00 o 5 p.m.</translation>
    </message>
    <message>
        <source>Type a time like 17:00, 5pm or 12:30pm</source>
        <translation>Escriba una hora como 17:00, 5 p.m. o 12:30 p.m.</translation>
    </message>
    <message>
        <source>and</source>
        <translation>y</translation>
    </message>
    <message>
        <source>for example 18:00</source>
        <translation>por ejemplo 18:00</translation>
    </message>
    <message>
        <source>do not remind again</source>
        <translation>no volver a recordar</translation>
    </message>
    <message>
        <source>If you have not answered, I say it again after this long</source>
        <translation>Si usted no ha respondido, lo repito pasado este tiempo</translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation>Cuá&amp;ndo:</translation>
    </message>
    <message>
        <source>&amp;Time:</source>
        <translation>Ho&amp;ra:</translation>
    </message>
    <message>
        <source>On these days
(none ticked: every day):</source>
        <translation>Estos días
(ninguno marcado: todos los días):</translation>
    </message>
    <message>
        <source>Remind again &amp;after:</source>
        <translation>Recordar otra ve&amp;z tras:</translation>
    </message>
    <message>
        <source>Please type the time, for example 17:00 or 5pm.</source>
        <translation>Escriba la hora, por ejemplo 17:00 o 5 p.m.</translation>
    </message>
    <message>
        <source>There is no time “%1” on the clock. Please type it like 17:00, 5pm or 12:30pm.</source>
        <translation>No existe la hora «%1» en el reloj. Escríbala así: 17:00, 5 p.m. o 12:30 p.m.</translation>
    </message>
    <message>
        <source>The two times are the same. Please give a time to start and a later time to end.</source>
        <translation>Las dos horas son iguales. Indique una hora de inicio y una hora de fin posterior.</translation>
    </message>
    <message>
        <source>Please tick the days.</source>
        <translation>Marque los días, por favor.</translation>
    </message>
</context>
<context>
    <name>ts::gui::DoingPanel</name>
    <message>
        <source>When I &amp;see you:</source>
        <translation>Cuando le &amp;vea:</translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet. Use “Show Me” in the main window to show me, for example, how you prepare food; then it appears here.</source>
        <translation>Todavía no me ha mostrado nada de lo que hace. Use «Muéstreme» en la ventana principal para mostrarme, por ejemplo, cómo prepara la comida; entonces aparecerá aquí.</translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation>«%1»</translation>
    </message>
    <message>
        <source>You have not shown me anything you do yet, so I cannot wait for it.</source>
        <translation>Todavía no me ha mostrado nada de lo que hace, así que no puedo esperarlo.</translation>
    </message>
</context>
<context>
    <name>ts::gui::Draft</name>
    <message>
        <source>Say: %1</source>
        <translation>Decir: %1</translation>
    </message>
    <message>
        <source>New behaviour</source>
        <translation>Comportamiento nuevo</translation>
    </message>
    <message>
        <source>Teach me at least one thing to do first.</source>
        <translation>Primero enséñeme al menos una cosa que hacer.</translation>
    </message>
    <message>
        <source>Tell me when to do it, or choose “Only when I tell you”.</source>
        <translation>Dígame cuándo hacerlo, o elija «Solo cuando yo lo pida».</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the other conditions, or teach them as a separate behaviour.</source>
        <translation>Un recordatorio a una hora del día todavía no se puede combinar con otras condiciones. Quite las otras condiciones o enséñemelas como un comportamiento aparte.</translation>
    </message>
    <message>
        <source>A reminder needs words to say. Go back and add a “Say something” step.</source>
        <translation>Un recordatorio necesita palabras que decir. Vuelva atrás y añada un paso «Decir algo».</translation>
    </message>
    <message>
        <source>In a reminder I say the words last. Go back and move the “say” step to the end.</source>
        <translation>En un recordatorio digo las palabras al final. Vuelva atrás y mueva el paso «decir» al final.</translation>
    </message>
    <message>
        <source>Conditions joined by “or” must be timed the same way.</source>
        <translation>Las condiciones unidas con «o» deben tener el mismo tiempo.</translation>
    </message>
    <message>
        <source>Only one length of time can be used in a behaviour. Give every “for more than” the same time.</source>
        <translation>En un comportamiento solo se puede usar una duración. Ponga el mismo tiempo en cada «durante más de».</translation>
    </message>
    <message>
        <source>Only one thing can be “the moment it happens”. The others can be “while it is so”.</source>
        <translation>Solo una cosa puede ser «en el momento en que ocurre». Las demás pueden ser «mientras siga así».</translation>
    </message>
    <message>
        <source>“The moment it happens” and “for more than” cannot be used together.</source>
        <translation>«En el momento en que ocurre» y «durante más de» no se pueden usar juntos.</translation>
    </message>
    <message>
        <source>This behaviour was written in the technical view; it can be changed there.</source>
        <translation>Este comportamiento se escribió en la vista técnica; se puede cambiar allí.</translation>
    </message>
    <message>
        <source>every day at %1</source>
        <translation>todos los días a las %1</translation>
    </message>
    <message>
        <source>on %1 at %2</source>
        <translation>los %1 a las %2</translation>
    </message>
    <message>
        <source>, and again after %1 if I have not answered</source>
        <translation>, y otra vez al cabo de %1 si no ha respondido</translation>
    </message>
    <message>
        <source>the moment %1</source>
        <translation>en el momento en que %1</translation>
    </message>
    <message>
        <source>%1 for more than %2</source>
        <translation>%1 durante más de %2</translation>
    </message>
    <message>
        <source>, and again every %1 while it lasts</source>
        <translation>, y otra vez cada %1 mientras dure</translation>
    </message>
    <message>
        <source>It is so already: “%1” waits until it changes and becomes so again. If you mean “while it is so”, choose that.</source>
        <translation>Ya es así: «%1» espera a que cambie y vuelva a serlo. Si quiere decir «mientras sea así», elija eso.</translation>
    </message>
    <message>
        <source>“%1” is always so: it does not change when I do it.</source>
        <translation>«%1» siempre es así: no cambia cuándo lo hago.</translation>
    </message>
    <message>
        <source>You taught me “%1” twice; once is enough.</source>
        <translation>Me ha enseñado «%1» dos veces; con una basta.</translation>
    </message>
    <message>
        <source>“%1” and “%2” are both moments: they will almost never happen at the same time, so I would hardly ever do it. Make one of them “while it is so” or “at some time within the last”.</source>
        <translation>«%1» y «%2» son dos momentos: casi nunca ocurrirán a la vez, así que casi nunca lo haría. Ponga uno de ellos en «mientras sea así» o «en algún momento de los últimos».</translation>
    </message>
    <message>
        <source>“%1” lasts only a moment: together with other conditions I would hardly ever find them all so. Choose “the moment it happens” or “at some time within the last”.</source>
        <translation>«%1» dura solo un momento: junto con otras condiciones casi nunca las encontraría todas así. Elija «en el momento en que ocurre» o «en algún momento de los últimos».</translation>
    </message>
    <message>
        <source>“%1” is either so or not, so this is always true: I would do it all the time.</source>
        <translation>«%1» o es así o no lo es, así que esto siempre es verdad: lo haría todo el tiempo.</translation>
    </message>
    <message>
        <source>“%1” cannot be two things at once, so I would never do it.</source>
        <translation>«%1» no puede ser dos cosas a la vez, así que nunca lo haría.</translation>
    </message>
</context>
<context>
    <name>ts::gui::DraftEdit</name>
    <message>
        <source>learn a step</source>
        <translation>aprender un paso</translation>
    </message>
    <message>
        <source>remove a step</source>
        <translation>quitar un paso</translation>
    </message>
    <message>
        <source>move a step</source>
        <translation>mover un paso</translation>
    </message>
    <message>
        <source>learn a condition</source>
        <translation>aprender una condición</translation>
    </message>
    <message>
        <source>remove a condition</source>
        <translation>quitar una condición</translation>
    </message>
    <message>
        <source>only when asked</source>
        <translation>solo cuando se pida</translation>
    </message>
    <message>
        <source>not only when asked</source>
        <translation>no solo cuando se pida</translation>
    </message>
    <message>
        <source>name it</source>
        <translation>ponerle nombre</translation>
    </message>
    <message>
        <source>change a step</source>
        <translation>cambiar un paso</translation>
    </message>
    <message>
        <source>change a condition</source>
        <translation>cambiar una condición</translation>
    </message>
</context>
<context>
    <name>ts::gui::FetchDetails</name>
    <message>
        <source>Choose one of the things in the house</source>
        <translation>Elija una de las cosas de la casa</translation>
    </message>
    <message>
        <source>Choose where in the house it should go</source>
        <translation>Elija a qué lugar de la casa debe ir</translation>
    </message>
    <message>
        <source>What should I &amp;take?</source>
        <translation>¿Qué debo &amp;llevar?</translation>
    </message>
    <message>
        <source>&amp;Where should I take it?</source>
        <translation>¿&amp;Dónde debo llevarlo?</translation>
    </message>
    <message>
        <source>I put it down there, or hand it over there when my arm cannot.</source>
        <translation>Lo dejo allí, o lo entrego allí cuando mi brazo no puede.</translation>
    </message>
    <message>
        <source>To which &amp;table?</source>
        <translation>¿A qué &amp;mesa?</translation>
    </message>
    <message>
        <source>I carry it on my tray; what my arm cannot pick up, you put on my tray.</source>
        <translation>Lo llevo en mi bandeja; lo que mi brazo no puede coger, usted lo pone en mi bandeja.</translation>
    </message>
    <message>
        <source>What should I &amp;bring you?</source>
        <translation>¿Qué debo &amp;traerle?</translation>
    </message>
    <message>
        <source>I look for it where it is at the time, and bring it to wherever you are.</source>
        <translation>Lo busco donde esté en ese momento y se lo llevo a donde usted esté.</translation>
    </message>
    <message>
        <source>What should I carr&amp;y?</source>
        <translation>¿Qué debo t&amp;ransportar?</translation>
    </message>
</context>
<context>
    <name>ts::gui::HistoryModel</name>
    <message>
        <source>Started “%1”</source>
        <translation>Empecé «%1»</translation>
    </message>
    <message>
        <source>Stopped “%1”</source>
        <translation>Detuve «%1»</translation>
    </message>
    <message>
        <source>Broke off “%1” for something more important</source>
        <translation>Interrumpí «%1» por algo más importante</translation>
    </message>
    <message>
        <source>Finished “%1”</source>
        <translation>Terminé «%1»</translation>
    </message>
    <message>
        <source>Could not finish “%1”: %2</source>
        <translation>No pude terminar «%1»: %2</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Cuándo</translation>
    </message>
    <message>
        <source>What I did</source>
        <translation>Lo que hice</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Por qué</translation>
    </message>
    <message>
        <source> and </source>
        <translation> y </translation>
    </message>
    <message>
        <source>because %1</source>
        <translation>porque %1</translation>
    </message>
    <message>
        <source>all its steps are done</source>
        <translation>todos sus pasos están hechos</translation>
    </message>
    <message>
        <source>it had done what it was for</source>
        <translation>había hecho lo que tenía que hacer</translation>
    </message>
    <message>
        <source>At %1 on %2: %3.</source>
        <translation>A las %1 del %2: %3.</translation>
    </message>
    <message>
        <source>This is “%1”, which you taught me: %2</source>
        <translation>Es «%1», lo que usted me enseñó: %2</translation>
    </message>
    <message>
        <source>It went wrong: %1. Then %2.</source>
        <translation>Salió mal: %1. Luego %2.</translation>
    </message>
    <message>
        <source>It stopped because %1.</source>
        <translation>Se detuvo porque %1.</translation>
    </message>
    <message>
        <source>I did it because %1.</source>
        <translation>Lo hice porque %1.</translation>
    </message>
    <message>
        <source>This step is %1.</source>
        <translation>Este paso es %1.</translation>
    </message>
    <message>
        <source>you had not answered the reminder yet</source>
        <translation>usted aún no había respondido al recordatorio</translation>
    </message>
    <message>
        <source>you answered “%1”</source>
        <translation>usted respondió «%1»</translation>
    </message>
    <message>
        <source>Stopped repeating “%1”</source>
        <translation>Dejé de repetir «%1»</translation>
    </message>
    <message>
        <source>Will repeat “%1” as taught</source>
        <translation>Repetiré «%1» como se me enseñó</translation>
    </message>
    <message>
        <source>Started “%1” again</source>
        <translation>Empecé «%1» otra vez</translation>
    </message>
</context>
<context>
    <name>ts::gui::HistoryPanel</name>
    <message>
        <source>Da&amp;y:</source>
        <translation>&amp;Día:</translation>
    </message>
    <message>
        <source>◀ &amp;Before</source>
        <translation>◀ An&amp;tes</translation>
    </message>
    <message>
        <source>Show the day before</source>
        <translation>Mostrar el día anterior</translation>
    </message>
    <message>
        <source>The day shown</source>
        <translation>El día mostrado</translation>
    </message>
    <message>
        <source>&amp;After ▶</source>
        <translation>Des&amp;pués ▶</translation>
    </message>
    <message>
        <source>Show the day after</source>
        <translation>Mostrar el día siguiente</translation>
    </message>
    <message>
        <source>T&amp;oday</source>
        <translation>H&amp;oy</translation>
    </message>
    <message>
        <source>Show today (in the house&apos;s time)</source>
        <translation>Mostrar hoy (en la hora de la casa)</translation>
    </message>
    <message>
        <source>Which behaviour to show</source>
        <translation>Qué comportamiento mostrar</translation>
    </message>
    <message>
        <source>Show the robot&apos;s helper ste&amp;ps</source>
        <translation>Mostrar los pasos a&amp;uxiliares del robot</translation>
    </message>
    <message>
        <source>Also list the small steps a taught behaviour uses to do things once per occasion</source>
        <translation>Mostrar también los pequeños pasos con los que un comportamiento enseñado hace algo una vez por ocasión</translation>
    </message>
    <message>
        <source>What I did</source>
        <translation>Lo que hice</translation>
    </message>
    <message>
        <source>The house at that moment</source>
        <translation>La casa en ese momento</translation>
    </message>
    <message>
        <source>Why, in full</source>
        <translation>Por qué, en detalle</translation>
    </message>
    <message>
        <source>Choose a behaviour and a time: I say which of its conditions were not met then</source>
        <translation>Elija un comportamiento y una hora: le digo cuáles de sus condiciones no se cumplían entonces</translation>
    </message>
    <message>
        <source>E&amp;xport to CSV…</source>
        <translation>E&amp;xportar a CSV…</translation>
    </message>
    <message>
        <source>Save the entries listed here as a file a spreadsheet can open</source>
        <translation>Guardar las entradas de esta lista en un archivo que abre una hoja de cálculo</translation>
    </message>
    <message>
        <source>All behaviours</source>
        <translation>Todos los comportamientos</translation>
    </message>
    <message>
        <source>I did nothing on this day that is listed here.</source>
        <translation>Este día no hice nada de lo que se muestra aquí.</translation>
    </message>
    <message>
        <source>Choose a line to see the house at that moment and why.</source>
        <translation>Elija una línea para ver la casa en ese momento y por qué.</translation>
    </message>
    <message>
        <source>No picture was taken for this moment.</source>
        <translation>No se tomó ninguna imagen de este momento.</translation>
    </message>
    <message>
        <source>date</source>
        <translation>fecha</translation>
    </message>
    <message>
        <source>time</source>
        <translation>hora</translation>
    </message>
    <message>
        <source>behaviour</source>
        <translation>comportamiento</translation>
    </message>
    <message>
        <source>event</source>
        <translation>evento</translation>
    </message>
    <message>
        <source>what</source>
        <translation>qué</translation>
    </message>
    <message>
        <source>why</source>
        <translation>por qué</translation>
    </message>
    <message>
        <source>what-the-robot-did-%1.csv</source>
        <translation>lo-que-hizo-el-robot-%1.csv</translation>
    </message>
    <message>
        <source>Export to CSV</source>
        <translation>Exportar a CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>Archivos CSV (*.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Could not export</source>
        <translation>No se pudo exportar</translation>
    </message>
    <message>
        <source>The list was not saved: %1</source>
        <translation>La lista no se guardó: %1</translation>
    </message>
    <message>
        <source>started</source>
        <translation>empezado</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>detenido</translation>
    </message>
    <message>
        <source>broken off</source>
        <translation>interrumpido</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>terminado</translation>
    </message>
    <message>
        <source>step</source>
        <translation>paso</translation>
    </message>
    <message>
        <source>went wrong</source>
        <translation>salió mal</translation>
    </message>
    <message>
        <source>Sho&amp;w only:</source>
        <translation>Mostrar so&amp;lo:</translation>
    </message>
    <message>
        <source>Why d&amp;idn&apos;t it do it?…</source>
        <translation>¿Por &amp;qué no lo hizo?…</translation>
    </message>
    <message>
        <source>Saved 1 line to %1.</source>
        <translation>Se ha guardado 1 línea en %1.</translation>
    </message>
    <message>
        <source>Saved %1 lines to %2.</source>
        <translation>Se han guardado %1 líneas en %2.</translation>
    </message>
</context>
<context>
    <name>ts::gui::HousePanel</name>
    <message>
        <source>The thing in the room: a door, a light, the TV, a seat …</source>
        <translation>La cosa de la habitación: una puerta, una luz, la tele, un asiento …</translation>
    </message>
    <message>
        <source>In the r&amp;oom:</source>
        <translation>En la ha&amp;bitación:</translation>
    </message>
    <message>
        <source>The t&amp;hing:</source>
        <translation>El ob&amp;jeto:</translation>
    </message>
    <message>
        <source>&amp;Is:</source>
        <translation>&amp;Está:</translation>
    </message>
    <message>
        <source>while it is so</source>
        <translation>mientras siga así</translation>
    </message>
    <message>
        <source>the moment it happens (once each time)</source>
        <translation>en el momento en que ocurre (una vez por ocasión)</translation>
    </message>
    <message>
        <source>for more than</source>
        <translation>durante más de</translation>
    </message>
    <message>
        <source>at some time within the last</source>
        <translation>en algún momento dentro de los últimos</translation>
    </message>
    <message>
        <source>For things that happen only for a moment, like the doorbell</source>
        <translation>Para cosas que solo duran un momento, como el timbre</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nunca</translation>
    </message>
    <message>
        <source>If it is still so, I do it again after this long. “never”: only once.</source>
        <translation>Si sigue así, lo vuelvo a hacer pasado este tiempo. «nunca»: solo una vez.</translation>
    </message>
    <message>
        <source>    and &amp;again every</source>
        <translation>    y otra &amp;vez cada</translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation>Toda la casa</translation>
    </message>
    <message>
        <source>Please choose the thing in the room.</source>
        <translation>Elija la cosa de la habitación, por favor.</translation>
    </message>
</context>
<context>
    <name>ts::gui::HouseWidget</name>
    <message>
        <source>The house</source>
        <translation>La casa</translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation>Haga clic en el lugar de la casa.</translation>
    </message>
    <message>
        <source>Click the picture of a light, the TV or a door to switch it. Click the floor to walk there, a seat to sit down. Drag yourself to move. The mouse wheel zooms.</source>
        <translation>Haga clic en el dibujo de una luz, la tele o una puerta para cambiarla. Haga clic en el suelo para ir allí, en un asiento para sentarse. Arrástrese para moverse. La rueda del ratón hace zoom.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>ts::gui::Language</name>
    <message>
        <source>There is no translation into “%1”.</source>
        <translation>No hay traducción al idioma «%1».</translation>
    </message>
    <message>
        <source>The translation into “%1” is missing from this program.</source>
        <translation>A este programa le falta la traducción al idioma «%1».</translation>
    </message>
</context>
<context>
    <name>ts::gui::MainWindow</name>
    <message>
        <source>Teach Me – Show Me: %1</source>
        <translation>Teach Me – Show Me: %1</translation>
    </message>
    <message>
        <source>The robot has not said anything yet.</source>
        <translation>El robot todavía no ha dicho nada.</translation>
    </message>
    <message>
        <source>Teach me something &amp;new</source>
        <translation>Enséñeme algo &amp;nuevo</translation>
    </message>
    <message>
        <source>Teach the robot what to do, and when (Ctrl+N)</source>
        <translation>Enseñe al robot qué hacer y cuándo (Ctrl+N)</translation>
    </message>
    <message>
        <source>What I was &amp;taught</source>
        <translation>Lo que me en&amp;señó</translation>
    </message>
    <message>
        <source>What I &amp;did</source>
        <translation>Lo que &amp;hice</translation>
    </message>
    <message>
        <source>The &amp;house now</source>
        <translation>La &amp;casa ahora</translation>
    </message>
    <message>
        <source>The robot said: “%1” (at %2)</source>
        <translation>El robot dijo: «%1» (a las %2)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>T&amp;each</source>
        <translation>&amp;Enseñar</translation>
    </message>
    <message>
        <source>Teach me something &amp;new…</source>
        <translation>Enséñeme algo &amp;nuevo…</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;Bigger text</source>
        <translation>Texto más &amp;grande</translation>
    </message>
    <message>
        <source>&amp;Smaller text</source>
        <translation>Texto más &amp;pequeño</translation>
    </message>
    <message>
        <source>S&amp;peak aloud</source>
        <translation>Hablar en &amp;voz alta</translation>
    </message>
    <message>
        <source>The robot says its words out loud as well as in the speech bubble</source>
        <translation>El robot dice sus palabras en voz alta, además de mostrarlas en el bocadillo</translation>
    </message>
    <message>
        <source>&amp;Technical details (for installers)</source>
        <translation>Detalles &amp;técnicos (para instaladores)</translation>
    </message>
    <message>
        <source>Text size %1 %</source>
        <translation>Tamaño del texto %1 %</translation>
    </message>
    <message>
        <source>The house now</source>
        <translation>La casa ahora</translation>
    </message>
    <message>
        <source>Technical details: every behaviour I run</source>
        <translation>Detalles técnicos: todos los comportamientos que ejecuto</translation>
    </message>
    <message>
        <source>Click the place on the house.</source>
        <translation>Haga clic en el lugar de la casa.</translation>
    </message>
    <message>
        <source>I will do this from now on.</source>
        <translation>A partir de ahora lo haré.</translation>
    </message>
    <message>
        <source>Teach me something new</source>
        <translation>Enséñeme algo nuevo</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <source>Please finish or cancel Teach Me first, then choose the language.</source>
        <translation>Termine o cancele primero «Enséñeme algo nuevo» y después elija el idioma.</translation>
    </message>
    <message>
        <source>&amp;Show me</source>
        <translation>&amp;Muéstreme</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Configuración…</translation>
    </message>
    <message>
        <source>Settings saved.</source>
        <translation>Configuración guardada.</translation>
    </message>
    <message>
        <source>Every behaviour I run, as the templates made it. Double-click a priority to change it (higher wins); untick “Interruptible” so nothing can break it off; tick “Once per occasion” so it acts once until its conditions have stopped holding.</source>
        <translation>Todos los comportamientos que ejecuto, tal como los crearon las plantillas. Haga doble clic en una prioridad para cambiarla (gana la más alta); desmarque «Interrumpible» para que nada pueda interrumpirlo; marque «Una vez por ocasión» para que actúe una sola vez hasta que sus condiciones dejen de cumplirse.</translation>
    </message>
    <message>
        <source>&amp;Messages to carers…</source>
        <translation>&amp;Mensajes a los cuidadores…</translation>
    </message>
    <message>
        <source>&amp;Export behaviours…</source>
        <translation>&amp;Exportar comportamientos…</translation>
    </message>
    <message>
        <source>Save the behaviours in a file, to take them to another home</source>
        <translation>Guardar los comportamientos en un archivo, para llevarlos a otra casa</translation>
    </message>
    <message>
        <source>&amp;Import behaviours…</source>
        <translation>&amp;Importar comportamientos…</translation>
    </message>
    <message>
        <source>Add the behaviours of a file another home exported</source>
        <translation>Añadir los comportamientos de un archivo que exportó otra casa</translation>
    </message>
    <message>
        <source>Export behaviours</source>
        <translation>Exportar comportamientos</translation>
    </message>
    <message>
        <source>behaviours.json</source>
        <translation>comportamientos.json</translation>
    </message>
    <message>
        <source>Behaviours (*.json)</source>
        <translation>Comportamientos (*.json)</translation>
    </message>
    <message>
        <source>Import behaviours</source>
        <translation>Importar comportamientos</translation>
    </message>
    <message>
        <source>Teach Me – Show Me: %1 (the real house)</source>
        <translation>Teach Me – Show Me: %1 (la casa real)</translation>
    </message>
    <message>
        <source>When the house started</source>
        <translation>Al arrancar la casa</translation>
    </message>
    <message>
        <source>The house has started. Please note:</source>
        <translation>La casa ha arrancado. Tenga en cuenta:</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more (teachshow simulate lists them all).</source>
        <translation>
            <numerusform>… y %n más (teachshow simulate las muestra todas).</numerusform>
            <numerusform>… y %n más (teachshow simulate las muestra todas).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::gui::MessagesDialog</name>
    <message>
        <source>Messages to carers</source>
        <translation>Mensajes a los cuidadores</translation>
    </message>
    <message>
        <source>Messages to carers, newest first</source>
        <translation>Mensajes a los cuidadores, los más recientes primero</translation>
    </message>
    <message>
        <source>No messages yet. When a behaviour sends a message to a carer, it shows here.</source>
        <translation>Todavía no hay mensajes. Cuando un comportamiento envía un mensaje a un cuidador, aparece aquí.</translation>
    </message>
    <message>
        <source>Messages to carers: %1, newest first.</source>
        <translation>Mensajes a los cuidadores: %1, los más recientes primero.</translation>
    </message>
</context>
<context>
    <name>ts::gui::OutboxModel</name>
    <message>
        <source>The messages could not be read: %1</source>
        <translation>No se pudieron leer los mensajes: %1</translation>
    </message>
    <message>
        <source>Sent</source>
        <translation>Enviado</translation>
    </message>
    <message>
        <source>Could not be sent</source>
        <translation>No se pudo enviar</translation>
    </message>
    <message>
        <source>Waiting: no way to send messages is set up</source>
        <translation>En espera: no hay ninguna forma de enviar mensajes configurada</translation>
    </message>
    <message>
        <source>“%1” asked for it</source>
        <translation>«%1» lo pidió</translation>
    </message>
    <message>
        <source>To %1: %2</source>
        <translation>Para %1: %2</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Cuándo</translation>
    </message>
    <message>
        <source>To</source>
        <translation>Para</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Mensaje</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Por qué</translation>
    </message>
</context>
<context>
    <name>ts::gui::PlacePanel</name>
    <message>
        <source>you are</source>
        <translation>usted está</translation>
    </message>
    <message>
        <source>I (the robot) am</source>
        <translation>yo (el robot) estoy</translation>
    </message>
    <message>
        <source>Show me on the house</source>
        <translation>Muéstremelo en la casa</translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation>Haga clic aquí y después en el lugar del dibujo de la casa</translation>
    </message>
    <message>
        <source>for more than</source>
        <translation>durante más de</translation>
    </message>
    <message>
        <source>&amp;When:</source>
        <translation>Cuá&amp;ndo:</translation>
    </message>
    <message>
        <source>In or &amp;at:</source>
        <translation>&amp;En o junto a:</translation>
    </message>
    <message>
        <source>in the %1</source>
        <translation>en %1</translation>
    </message>
    <message>
        <source>at the %1</source>
        <translation>junto a %1</translation>
    </message>
    <message>
        <source>Please choose the place.</source>
        <translation>Elija el lugar, por favor.</translation>
    </message>
</context>
<context>
    <name>ts::gui::PlanPreview</name>
    <message>
        <source>go into the %1</source>
        <translation>entrar en %1</translation>
    </message>
    <message>
        <source>go to the %1</source>
        <translation>ir a %1</translation>
    </message>
    <message>
        <source>come to you</source>
        <translation>ir hacia usted</translation>
    </message>
    <message>
        <source>pick up the %1</source>
        <translation>coger %1</translation>
    </message>
    <message>
        <source>put the %1 down there</source>
        <translation>dejar %1 allí</translation>
    </message>
    <message>
        <source>hand you the %1 on my tray</source>
        <translation>darle %1 en mi bandeja</translation>
    </message>
    <message>
        <source>ask you to put the %1 on my tray</source>
        <translation>pedirle que ponga %1 en mi bandeja</translation>
    </message>
    <message>
        <source>%1 and %2</source>
        <translation>%1 y %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>“%1”: as the house is now I could not, because %2. You can save it all the same: I plan again each time, and the house may have changed by then.</source>
        <translation>«%1»: tal como está la casa ahora, no podría, porque %2. Puede guardarlo de todos modos: vuelvo a planificar cada vez, y la casa puede haber cambiado para entonces.</translation>
    </message>
    <message>
        <source>“%1”: as the house is now there is nothing to do.</source>
        <translation>«%1»: tal como está la casa ahora, no hay nada que hacer.</translation>
    </message>
    <message>
        <source>%1 …</source>
        <translation>%1 …</translation>
    </message>
    <message>
        <source>“%1”: as the house is now I will %2.</source>
        <translation>«%1»: tal como está la casa ahora, voy a %2.</translation>
    </message>
</context>
<context>
    <name>ts::gui::QuestionBar</name>
    <message>
        <source>The robot asks: %1</source>
        <translation>El robot pregunta: %1</translation>
    </message>
    <message>
        <source>Answer the robot: “%1” (Alt+%2)</source>
        <translation>Responder al robot: «%1» (Alt+%2)</translation>
    </message>
    <message>
        <source>The robot&apos;s screen offers:</source>
        <translation>La pantalla del robot ofrece:</translation>
    </message>
</context>
<context>
    <name>ts::gui::RecordingListModel</name>
    <message>
        <source>What I am NOT doing</source>
        <translation>Lo que NO estoy haciendo</translation>
    </message>
    <message>
        <source>%1: %2 %3, still recording</source>
        <translation>%1: %2 %3, grabando todavía</translation>
    </message>
    <message>
        <source>%1: %2 %3, %4</source>
        <translation>%1: %2 %3, %4</translation>
    </message>
    <message>
        <source>Things you did that are none of the activities: I learn to tell them apart.</source>
        <translation>Cosas que usted hizo que no son ninguna de las actividades: aprendo a distinguirlas.</translation>
    </message>
    <message>
        <source>A recording of “%1”. Select it to rename or delete it.</source>
        <translation>Una grabación de «%1». Selecciónela para cambiarle el nombre o eliminarla.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ReviewPage</name>
    <message>
        <source>Is this right?</source>
        <translation>¿Es correcto?</translation>
    </message>
    <message>
        <source>This is what you have taught me. Press “Back” to change something, or “Make me do this from now on” when you are happy with it.</source>
        <translation>Esto es lo que me ha enseñado. Pulse «Atrás» para cambiar algo, o «Hacerlo desde ahora» cuando esté conforme.</translation>
    </message>
    <message>
        <source>The name I show in the list of things I have been taught</source>
        <translation>El nombre que muestro en la lista de cosas que me ha enseñado</translation>
    </message>
    <message>
        <source>&amp;Call it:</source>
        <translation>&amp;Nombre:</translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation>Mostrar los detalles &amp;técnicos</translation>
    </message>
    <message>
        <source>For installers: the behaviours, memory flags and database queries I will use</source>
        <translation>Para instaladores: los comportamientos, las marcas de memoria y las consultas a la base de datos que usaré</translation>
    </message>
    <message>
        <source>What you have taught me:</source>
        <translation>Lo que me ha enseñado:</translation>
    </message>
    <message>
        <source>When you tell me: %1.</source>
        <translation>Cuando usted me lo pida: %1.</translation>
    </message>
    <message>
        <source>, then </source>
        <translation>, después </translation>
    </message>
    <message>
        <source>A skill (a behaviour run by other behaviours), no preconditions.</source>
        <translation>Una habilidad (un comportamiento que ejecutan otros comportamientos), sin condiciones previas.</translation>
    </message>
    <message>
        <source>Template: %1, priority %2, %3</source>
        <translation>Plantilla: %1, prioridad %2, %3</translation>
    </message>
    <message>
        <source>interruptible</source>
        <translation>interrumpible</translation>
    </message>
    <message>
        <source>not interruptible</source>
        <translation>no interrumpible</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Trigger</source>
        <translation>Disparador</translation>
    </message>
    <message>
        <source>Precondition</source>
        <translation>Condición previa</translation>
    </message>
    <message>
        <source>Also</source>
        <translation>Además</translation>
    </message>
    <message>
        <source>Saved now as these behaviours:</source>
        <translation>Guardado ahora como estos comportamientos:</translation>
    </message>
    <message>
        <source>• %1 (priority %2, %3)</source>
        <translation>• %1 (prioridad %2, %3)</translation>
    </message>
    <message>
        <source>Memory flags (semantic sensors): %1</source>
        <translation>Marcas de memoria (sensores semánticos): %1</translation>
    </message>
    <message>
        <source>The templates also make the reset behaviours and memory flags when it is saved; the technical view in the main window lists them.</source>
        <translation>Al guardarlo, las plantillas crean también los comportamientos de reinicio y las marcas de memoria; la vista técnica de la ventana principal los muestra.</translation>
    </message>
    <message>
        <source>Please give it a name, so you can find it in the list (for example “%1”).</source>
        <translation>Póngale un nombre, para encontrarlo en la lista (por ejemplo «%1»).</translation>
    </message>
</context>
<context>
    <name>ts::gui::RobotVoice</name>
    <message>
        <source>The robot&apos;s voice cannot be heard on this computer, so its words are shown in a speech bubble in the house instead.</source>
        <translation>La voz del robot no se puede oír en este ordenador, así que sus palabras se muestran en un bocadillo en la casa.</translation>
    </message>
</context>
<context>
    <name>ts::gui::RulesDialog</name>
    <message>
        <source>What I have learnt</source>
        <translation>Lo que he aprendido</translation>
    </message>
    <message>
        <source>These are the rules I use to recognise each activity. The figure in brackets is how often the rule was right in what you showed me.</source>
        <translation>Estas son las reglas que uso para reconocer cada actividad. La cifra entre paréntesis indica cuántas veces acertó la regla en lo que usted me mostró.</translation>
    </message>
    <message>
        <source>The rules</source>
        <translation>Las reglas</translation>
    </message>
    <message>
        <source>Show the &amp;technical details</source>
        <translation>Mostrar los detalles &amp;técnicos</translation>
    </message>
    <message>
        <source>Every rule set of the boosted C4.5 model, and what it learnt from</source>
        <translation>Cada conjunto de reglas del modelo C4.5 con boosting, y de qué aprendió</translation>
    </message>
    <message>
        <source>    Learnt from %1 moments of it and %2 other moments; boosted C4.5 rules, %3 trials:</source>
        <translation>    Aprendido de %1 momentos de ella y %2 momentos distintos; reglas C4.5 con boosting, %3 rondas:</translation>
    </message>
    <message>
        <source>    Trial %1</source>
        <translation>    Ronda %1</translation>
    </message>
    <message>
        <source>I have not learnt anything yet. Show me an activity, then press “Learn it”.</source>
        <translation>Todavía no he aprendido nada. Muéstreme una actividad y después pulse «Aprenderlo».</translation>
    </message>
</context>
<context>
    <name>ts::gui::Screenshots</name>
    <message>
        <source>Someone at the door</source>
        <translation>Alguien en la puerta</translation>
    </message>
</context>
<context>
    <name>ts::gui::SensorTableModel</name>
    <message>
        <source>nowhere</source>
        <translation>en ningún sitio</translation>
    </message>
    <message>
        <source>%1 is %2 since %3</source>
        <translation>%1: %2 desde %3</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Habitación</translation>
    </message>
    <message>
        <source>Now</source>
        <translation>Ahora</translation>
    </message>
    <message>
        <source>Since</source>
        <translation>Desde</translation>
    </message>
</context>
<context>
    <name>ts::gui::Session</name>
    <message>
        <source>Test of “%1”</source>
        <translation>Prueba de «%1»</translation>
    </message>
    <message>
        <source>you asked me to try it</source>
        <translation>usted me pidió que lo probara</translation>
    </message>
    <message>
        <source>The real house gave no sensors.</source>
        <translation>La casa real no dio ningún sensor.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, it cannot go faster.</source>
        <translation>Esta es la casa real: su hora es la hora real, no puede ir más rápido.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, it cannot be paused.</source>
        <translation>Esta es la casa real: su hora es la hora real, no se puede pausar.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time, I cannot jump ahead.</source>
        <translation>Esta es la casa real: su hora es la hora real, no puedo saltar adelante.</translation>
    </message>
    <message>
        <source>I do not know anything called “%1” any more.</source>
        <translation>Ya no conozco nada que se llame «%1».</translation>
    </message>
    <message>
        <source>“%1”, as you asked</source>
        <translation>«%1», como usted pidió</translation>
    </message>
    <message>
        <source>you asked me to do it now</source>
        <translation>usted me pidió que lo hiciera ahora</translation>
    </message>
    <message>
        <source>Something could not be saved: %1</source>
        <translation>No se pudo guardar algo: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::SettingsDialog</name>
    <message>
        <source>forever</source>
        <translation>para siempre</translation>
    </message>
    <message>
        <source>1 year</source>
        <translation>1 año</translation>
    </message>
    <message numerus="yes">
        <source>%n days</source>
        <translation>
            <numerusform>%n día</numerusform>
            <numerusform>%n días</numerusform>
        </translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Configuración</translation>
    </message>
    <message>
        <source>Older changes of the sensors are thinned out to save room</source>
        <translation>Los cambios más antiguos de los sensores se reducen para ahorrar espacio</translation>
    </message>
    <message>
        <source>&amp;Keep the detailed sensor log for:</source>
        <translation>&amp;Guardar el registro detallado de los sensores durante:</translation>
    </message>
    <message>
        <source>What you taught me, what you showed me and what I learnt are always kept.</source>
        <translation>Lo que me enseñó, lo que me mostró y lo que aprendí se guarda siempre.</translation>
    </message>
    <message>
        <source>The choice could not be saved: %1</source>
        <translation>No se pudo guardar la elección: %1</translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMe</name>
    <message>
        <source>I am already learning.</source>
        <translation>Ya estoy aprendiendo.</translation>
    </message>
    <message>
        <source>Please press “I have finished” first; then I can learn what you showed me.</source>
        <translation>Pulse primero «Ya he terminado»; después podré aprender lo que me ha mostrado.</translation>
    </message>
    <message>
        <source>There is nothing to learn yet: please show me an activity first.</source>
        <translation>Todavía no hay nada que aprender: muéstreme primero una actividad, por favor.</translation>
    </message>
    <message>
        <source>Learning was stopped. What I knew before is kept.</source>
        <translation>Se ha detenido el aprendizaje. Conservo lo que sabía antes.</translation>
    </message>
    <message>
        <source>I have learnt: %1. Press “Test me” and do it again to see whether I recognise it.</source>
        <translation>He aprendido: %1. Pulse «Pruébeme» y vuelva a hacerlo para ver si lo reconozco.</translation>
    </message>
    <message>
        <source>This activity is being recorded; please finish first.</source>
        <translation>Se está grabando esta actividad; termine primero, por favor.</translation>
    </message>
    <message>
        <source>I stopped before checking how well I recognise it.</source>
        <translation>Me detuve antes de comprobar si lo reconozco bien.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ShowMePanel</name>
    <message>
        <source>1 moment</source>
        <translation>1 momento</translation>
    </message>
    <message>
        <source>%1 moments</source>
        <translation>%1 momentos</translation>
    </message>
    <message>
        <source>Show me</source>
        <translation>Muéstreme</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>Cambiar el nombre</translation>
    </message>
    <message>
        <source>What should this activity be called?</source>
        <translation>¿Cómo debe llamarse esta actividad?</translation>
    </message>
    <message>
        <source>Learning “%1”… %p %</source>
        <translation>Aprendiendo «%1»… %p %</translation>
    </message>
    <message>
        <source>Show me what you do</source>
        <translation>Muéstreme lo que hace</translation>
    </message>
    <message>
        <source>Type what you are doing, press the green button and do it in the house (switch things on and off, move the person). Press the red button when you have finished.</source>
        <translation>Escriba lo que está haciendo, pulse el botón verde y hágalo en la casa (encienda y apague cosas, mueva a la persona). Pulse el botón rojo cuando haya terminado.</translation>
    </message>
    <message>
        <source>What are you &amp;doing?</source>
        <translation>¿&amp;Qué está haciendo?</translation>
    </message>
    <message>
        <source>for example: Preparing food</source>
        <translation>por ejemplo: Preparando la comida</translation>
    </message>
    <message>
        <source>A few words for what you are doing, such as “Preparing food” or “Watching TV”</source>
        <translation>Unas pocas palabras para lo que está haciendo, como «Preparando la comida» o «Viendo la tele»</translation>
    </message>
    <message>
        <source>Start showin&amp;g me</source>
        <translation>Empiece a mos&amp;trarme</translation>
    </message>
    <message>
        <source>I have &amp;finished</source>
        <translation>&amp;Ya he terminado</translation>
    </message>
    <message>
        <source>Press this when you have finished what you are showing me</source>
        <translation>Pulse aquí cuando haya terminado lo que me está mostrando</translation>
    </message>
    <message>
        <source>What you are showing me</source>
        <translation>Lo que me está mostrando</translation>
    </message>
    <message>
        <source>For</source>
        <translation>Duración</translation>
    </message>
    <message>
        <source>What you are showing me now</source>
        <translation>Lo que me está mostrando ahora</translation>
    </message>
    <message>
        <source>Record what I am &amp;NOT doing</source>
        <translation>&amp;Grabar lo que NO estoy haciendo</translation>
    </message>
    <message>
        <source>Do other things in the house (none of your activities), so I can tell them apart</source>
        <translation>Haga otras cosas en la casa (ninguna de sus actividades) para que yo aprenda a distinguirlas</translation>
    </message>
    <message>
        <source>What you have shown me</source>
        <translation>Lo que me ha mostrado</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>Grabaciones</translation>
    </message>
    <message>
        <source>Show me m&amp;ore of this</source>
        <translation>Muéstreme más de est&amp;o</translation>
    </message>
    <message>
        <source>Record the chosen activity once more, so I learn it better</source>
        <translation>Grabar una vez más la actividad elegida, para que la aprenda mejor</translation>
    </message>
    <message>
        <source>&amp;Rename…</source>
        <translation>Renom&amp;brar…</translation>
    </message>
    <message>
        <source>Give the chosen activity another name</source>
        <translation>Dar otro nombre a la actividad elegida</translation>
    </message>
    <message>
        <source>De&amp;lete…</source>
        <translation>E&amp;liminar…</translation>
    </message>
    <message>
        <source>Delete the chosen recording</source>
        <translation>Eliminar la grabación elegida</translation>
    </message>
    <message>
        <source>Le&amp;arn it</source>
        <translation>Apren&amp;derlo</translation>
    </message>
    <message>
        <source>Learn every activity you have shown me</source>
        <translation>Aprender todas las actividades que me ha mostrado</translation>
    </message>
    <message>
        <source>Read the r&amp;ules</source>
        <translation>Leer las &amp;reglas</translation>
    </message>
    <message>
        <source>See, in words, how I recognise each activity</source>
        <translation>Ver, con palabras, cómo reconozco cada actividad</translation>
    </message>
    <message>
        <source>Test &amp;me</source>
        <translation>&amp;Pruébeme</translation>
    </message>
    <message>
        <source>Do an activity again and see whether I recognise it</source>
        <translation>Vuelva a hacer una actividad y vea si la reconozco</translation>
    </message>
    <message>
        <source>Sto&amp;p learning</source>
        <translation>De&amp;jar de aprender</translation>
    </message>
    <message>
        <source>Please type what you are doing inside “%1” first, for example “Making a hot drink”.</source>
        <translation>Escriba primero lo que está haciendo dentro de «%1», por ejemplo «Preparando una bebida caliente».</translation>
    </message>
    <message>
        <source>Please type what you are doing first, for example “Preparing food”.</source>
        <translation>Escriba primero lo que está haciendo, por ejemplo «Preparando la comida».</translation>
    </message>
    <message>
        <source>That name is too long (%1 letters). Please use a few words, at most %2 letters.</source>
        <translation>Ese nombre es demasiado largo (%1 letras). Use unas pocas palabras, %2 letras como máximo.</translation>
    </message>
    <message>
        <source>You are already showing me three activities inside each other, which is as deep as I can go. Press “I have finished” first.</source>
        <translation>Ya me está mostrando tres actividades una dentro de otra, que es lo máximo que puedo seguir. Pulse primero «Ya he terminado».</translation>
    </message>
    <message>
        <source>You have already shown me “%1”. To show me more of it, choose one of its recordings below and press “Show me more of this”; or type another name.</source>
        <translation>Ya me ha mostrado «%1». Para mostrarme más, elija una de sus grabaciones abajo y pulse «Muéstreme más de esto»; o escriba otro nombre.</translation>
    </message>
    <message>
        <source>You are recording what you are NOT doing; press “I have finished” first.</source>
        <translation>Está grabando lo que NO está haciendo; pulse primero «Ya he terminado».</translation>
    </message>
    <message>
        <source>Do it in the house now. Press the red button when it is done.</source>
        <translation>Hágalo ahora en la casa. Pulse el botón rojo cuando haya acabado.</translation>
    </message>
    <message>
        <source>what you are not doing</source>
        <translation>lo que no está haciendo</translation>
    </message>
    <message>
        <source>“%1” has finished. Carry on, or press the red button again.</source>
        <translation>«%1» ha terminado. Siga, o vuelva a pulsar el botón rojo.</translation>
    </message>
    <message>
        <source>Thank you: I stored %1 of “%2”.</source>
        <translation>Gracias: he guardado %1 de «%2».</translation>
    </message>
    <message>
        <source>Now do other things in the house, none of your activities. Press the red button when you have finished.</source>
        <translation>Ahora haga otras cosas en la casa, que no sean ninguna de sus actividades. Pulse el botón rojo cuando haya terminado.</translation>
    </message>
    <message>
        <source>Please type a name, for example “Preparing food”.</source>
        <translation>Escriba un nombre, por ejemplo «Preparando la comida».</translation>
    </message>
    <message>
        <source>“%1” is now called “%2”.</source>
        <translation>«%1» ahora se llama «%2».</translation>
    </message>
    <message>
        <source>what you are NOT doing</source>
        <translation>lo que NO está haciendo</translation>
    </message>
    <message>
        <source>Delete this recording of “%1”? This cannot be undone.</source>
        <translation>¿Eliminar esta grabación de «%1»? No se podrá deshacer.</translation>
    </message>
    <message>
        <source>The recording is deleted. Press “Learn it” to learn again from what is left.</source>
        <translation>La grabación se ha eliminado. Pulse «Aprenderlo» para volver a aprender con lo que queda.</translation>
    </message>
    <message>
        <source>Doing something as part of it? Type &amp;what:</source>
        <translation>¿Hace algo como parte de ello? Escriba &amp;qué:</translation>
    </message>
    <message>
        <source>Start this &amp;inside it</source>
        <translation>Empezar es&amp;to dentro</translation>
    </message>
    <message>
        <source>Start a smaller activity inside “%1” (up to three levels)</source>
        <translation>Empezar una actividad más pequeña dentro de «%1» (hasta tres niveles)</translation>
    </message>
    <message>
        <source>Start recording what you do in the house</source>
        <translation>Empezar a grabar lo que hace en la casa</translation>
    </message>
    <message>
        <source>for example: Making a hot drink</source>
        <translation>por ejemplo: Preparando una bebida caliente</translation>
    </message>
    <message>
        <source>Press this when “%1” is done</source>
        <translation>Pulse aquí cuando haya acabado «%1»</translation>
    </message>
    <message>
        <source>what I am NOT doing</source>
        <translation>lo que NO estoy haciendo</translation>
    </message>
    <message>
        <source>I am watching what you do that is NOT one of your activities.</source>
        <translation>Estoy observando lo que hace que NO es ninguna de sus actividades.</translation>
    </message>
    <message>
        <source>I am watching: “%1”.</source>
        <translation>Estoy observando: «%1».</translation>
    </message>
    <message>
        <source>I am watching: “%1”, inside “%2”.</source>
        <translation>Estoy observando: «%1», dentro de «%2».</translation>
    </message>
    <message>
        <source>What I am NOT doing</source>
        <translation>Lo que NO estoy haciendo</translation>
    </message>
    <message>
        <source>Stored so far: %1.</source>
        <translation>Guardado hasta ahora: %1.</translation>
    </message>
    <message>
        <source>Checking what I learnt on what you showed me… %p %</source>
        <translation>Compruebo lo aprendido con lo que me mostró… %p %</translation>
    </message>
    <message>
        <source>How well I recognise what you showed me (I checked each demonstration with what I learnt from the others):</source>
        <translation>Cómo reconozco lo que me mostró (comprobé cada demostración con lo que aprendí de las demás):</translation>
    </message>
</context>
<context>
    <name>ts::gui::SkillListModel</name>
    <message>
        <source>Go to a place</source>
        <translation>Ir a un lugar</translation>
    </message>
    <message>
        <source>Come to where you are</source>
        <translation>Ir adonde esté usted</translation>
    </message>
    <message>
        <source>Say something</source>
        <translation>Decir algo</translation>
    </message>
    <message>
        <source>Raise or lower my tray</source>
        <translation>Subir o bajar mi bandeja</translation>
    </message>
    <message>
        <source>Wait a while</source>
        <translation>Esperar un rato</translation>
    </message>
    <message>
        <source>What I learnt: “%1”</source>
        <translation>Lo que aprendí: «%1»</translation>
    </message>
    <message>
        <source>I drive to a place in the house that you choose.</source>
        <translation>Voy al lugar de la casa que usted elija.</translation>
    </message>
    <message>
        <source>I come to wherever you are at the time.</source>
        <translation>Voy adonde esté usted en ese momento.</translation>
    </message>
    <message>
        <source>I say the words you type, out loud and in a speech bubble.</source>
        <translation>Digo las palabras que usted escriba, en voz alta y en un bocadillo.</translation>
    </message>
    <message>
        <source>I raise my tray (to carry something) or lower it.</source>
        <translation>Subo mi bandeja (para llevar algo) o la bajo.</translation>
    </message>
    <message>
        <source>I wait for a while before the next step.</source>
        <translation>Espero un rato antes del paso siguiente.</translation>
    </message>
    <message>
        <source>Something I learnt before, used as one step of this.</source>
        <translation>Algo que aprendí antes, usado como un paso de esto.</translation>
    </message>
    <message>
        <source>Bring me something</source>
        <translation>Traerme algo</translation>
    </message>
    <message>
        <source>Take something to a place</source>
        <translation>Llevar algo a un lugar</translation>
    </message>
    <message>
        <source>Carry something to the table</source>
        <translation>Llevar algo a la mesa</translation>
    </message>
    <message>
        <source>I fetch a thing you choose and hand it to you, wherever it is then.</source>
        <translation>Traigo una cosa que usted elige y se la doy, esté donde esté entonces.</translation>
    </message>
    <message>
        <source>I take a thing you choose to a place you choose and put it down there.</source>
        <translation>Llevo una cosa que usted elige a un lugar que usted elige y la dejo allí.</translation>
    </message>
    <message>
        <source>I carry a thing you choose, such as the meal, to a table on my tray.</source>
        <translation>Llevo una cosa que usted elige, como la comida, a una mesa en mi bandeja.</translation>
    </message>
</context>
<context>
    <name>ts::gui::StepListModel</name>
    <message>
        <source>%1. %2</source>
        <translation>%1. %2</translation>
    </message>
</context>
<context>
    <name>ts::gui::TeachWizard</name>
    <message>
        <source>Teach me something new</source>
        <translation>Enséñeme algo nuevo</translation>
    </message>
    <message>
        <source>&amp;Next</source>
        <translation>&amp;Siguiente</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>A&amp;trás</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>&amp;Make me do this from now on</source>
        <translation>Hacerlo &amp;desde ahora</translation>
    </message>
    <message>
        <source>Go on to the next question</source>
        <translation>Pasar a la pregunta siguiente</translation>
    </message>
    <message>
        <source>Go back and change what you said</source>
        <translation>Volver atrás y cambiar lo que dijo</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Deshacer</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Rehacer</translation>
    </message>
    <message>
        <source>Change “%1”</source>
        <translation>Cambiar «%1»</translation>
    </message>
</context>
<context>
    <name>ts::gui::TechnicalModel</name>
    <message>
        <source>%1 (skill)</source>
        <translation>%1 (habilidad)</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(ninguno)</translation>
    </message>
    <message>
        <source>Behaviour</source>
        <translation>Comportamiento</translation>
    </message>
    <message>
        <source>Priority</source>
        <translation>Prioridad</translation>
    </message>
    <message>
        <source>Interruptible</source>
        <translation>Interrumpible</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Activo</translation>
    </message>
    <message>
        <source>Preconditions (SQL)</source>
        <translation>Condiciones previas (SQL)</translation>
    </message>
    <message>
        <source>Actions</source>
        <translation>Acciones</translation>
    </message>
    <message>
        <source>Ticked: after it has run, it waits until its conditions have stopped holding before it runs again. The same message to a carer is sent at most once in 10 minutes in any case.</source>
        <translation>Marcado: después de ejecutarse, espera a que sus condiciones dejen de cumplirse antes de volver a ejecutarse. En todo caso, un mismo mensaje a un cuidador se envía como mucho una vez cada 10 minutos.</translation>
    </message>
    <message>
        <source>Once per occasion</source>
        <translation>Una vez por ocasión</translation>
    </message>
</context>
<context>
    <name>ts::gui::TestView</name>
    <message>
        <source>Test me</source>
        <translation>Pruébeme</translation>
    </message>
    <message>
        <source>Do the activity again in the house. A bar turns green when I think you are doing it (more than 50 % sure).</source>
        <translation>Vuelva a hacer la actividad en la casa. Una barra se pone verde cuando creo que la está haciendo (más del 50 % de seguridad).</translation>
    </message>
    <message>
        <source>I have not learnt any activity yet. Show me one first, then press “Learn it”.</source>
        <translation>Todavía no he aprendido ninguna actividad. Muéstreme una primero y después pulse «Aprenderlo».</translation>
    </message>
    <message>
        <source>How sure I was over the last %1 minutes:</source>
        <translation>Lo seguro que estaba en los últimos %1 minutos:</translation>
    </message>
    <message>
        <source>&amp;Back to showing me</source>
        <translation>Vo&amp;lver a mostrarme</translation>
    </message>
    <message>
        <source>Stop testing and go back to recording and learning</source>
        <translation>Dejar de probar y volver a grabar y aprender</translation>
    </message>
    <message>
        <source>%1 (part of “%2”)</source>
        <translation>%1 (parte de «%2»)</translation>
    </message>
    <message>
        <source>Why?</source>
        <translation>¿Por qué?</translation>
    </message>
    <message>
        <source>Show the rules behind my answer for “%1”</source>
        <translation>Mostrar las reglas en las que se basa mi respuesta sobre «%1»</translation>
    </message>
    <message>
        <source>I am %1 % sure you are “%2” because:</source>
        <translation>Estoy seguro al %1 % de que está «%2» porque:</translation>
    </message>
    <message>
        <source>no rule fits what is happening now.</source>
        <translation>ninguna regla encaja con lo que pasa ahora.</translation>
    </message>
</context>
<context>
    <name>ts::gui::ThingsModel</name>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Press Space to switch it</source>
        <translation>Pulse Espacio para cambiarlo</translation>
    </message>
</context>
<context>
    <name>ts::gui::ThingsPanel</name>
    <message>
        <source>&amp;Things in this room:</source>
        <translation>&amp;Cosas en esta habitación:</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Habitación</translation>
    </message>
    <message>
        <source>Things in this room</source>
        <translation>Cosas en esta habitación</translation>
    </message>
    <message>
        <source>Tick a thing to switch it on or open it; Space switches the one selected.</source>
        <translation>Marque una cosa para encenderla o abrirla; Espacio cambia la elegida.</translation>
    </message>
    <message>
        <source>Show &amp;names on the house</source>
        <translation>Mostrar los &amp;nombres</translation>
    </message>
    <message>
        <source>Write every thing&apos;s name under its picture</source>
        <translation>Escribir el nombre de cada cosa bajo su dibujo</translation>
    </message>
    <message>
        <source>The whole house</source>
        <translation>Toda la casa</translation>
    </message>
</context>
<context>
    <name>ts::gui::TimeControls</name>
    <message>
        <source>The time in the house</source>
        <translation>La hora en la casa</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>Pa&amp;usa</translation>
    </message>
    <message>
        <source>Stop the clock in the house (press again to go on)</source>
        <translation>Detener el reloj de la casa (vuelva a pulsar para seguir)</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Real time</source>
        <translation>Tiempo real</translation>
    </message>
    <message>
        <source>Time in the house runs %1 times faster</source>
        <translation>El tiempo de la casa pasa %1 veces más rápido</translation>
    </message>
    <message>
        <source>e.g. 11:59</source>
        <translation>ej. 11:59</translation>
    </message>
    <message>
        <source>Type a time of day and press “Go to” to move the clock on to it</source>
        <translation>Escriba una hora del día y pulse «Ir a» para adelantar el reloj hasta ella</translation>
    </message>
    <message>
        <source>&amp;Go to</source>
        <translation>I&amp;r a</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>  (paused)</source>
        <translation>  (en pausa)</translation>
    </message>
    <message>
        <source>“%1” is not a time on the clock. Type it like 11:59 or 5pm.</source>
        <translation>«%1» no es una hora del reloj. Escríbala así: 11:59 o 5 p.m.</translation>
    </message>
    <message>
        <source>The clock moved on to %1.</source>
        <translation>El reloj se ha adelantado a las %1.</translation>
    </message>
    <message>
        <source>This is the real house: its time is the real time</source>
        <translation>Esta es la casa real: su hora es la hora real</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhatPage</name>
    <message>
        <source>What should I do?</source>
        <translation>¿Qué debo hacer?</translation>
    </message>
    <message>
        <source>These are the things I can already do. Pick one, fill in the details and press “Learn it”. You can teach me several steps, one after the other.</source>
        <translation>Estas son las cosas que ya sé hacer. Elija una, complete los detalles y pulse «Aprenderlo». Puede enseñarme varios pasos, uno detrás de otro.</translation>
    </message>
    <message>
        <source>Things I can do</source>
        <translation>Cosas que sé hacer</translation>
    </message>
    <message>
        <source>Where should I go?</source>
        <translation>¿Adónde debo ir?</translation>
    </message>
    <message>
        <source>Choose a place in the house from the list</source>
        <translation>Elija un lugar de la casa en la lista</translation>
    </message>
    <message>
        <source>Show me on the &amp;house</source>
        <translation>Muéstremelo en la &amp;casa</translation>
    </message>
    <message>
        <source>Click this, then click the place on the picture of the house</source>
        <translation>Haga clic aquí y después en el lugar del dibujo de la casa</translation>
    </message>
    <message>
        <source>I will come to wherever you are at the time.</source>
        <translation>Iré adonde esté usted en ese momento.</translation>
    </message>
    <message>
        <source>&amp;What should I say?</source>
        <translation>¿&amp;Qué debo decir?</translation>
    </message>
    <message>
        <source>For example: It&apos;s time for your medicine</source>
        <translation>Por ejemplo: Es la hora de su medicina</translation>
    </message>
    <message>
        <source>Type the words I should say, then press Enter or “Learn it”</source>
        <translation>Escriba las palabras que debo decir y pulse Intro o «Aprenderlo»</translation>
    </message>
    <message>
        <source>Raise my tray (to carry something)</source>
        <translation>Subir mi bandeja (para llevar algo)</translation>
    </message>
    <message>
        <source>Lower my tray</source>
        <translation>Bajar mi bandeja</translation>
    </message>
    <message>
        <source>Wait for</source>
        <translation>Esperar</translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation>&amp;Aprenderlo</translation>
    </message>
    <message>
        <source>Put this step into my memory</source>
        <translation>Guardar este paso en mi memoria</translation>
    </message>
    <message>
        <source>Your steps, in order</source>
        <translation>Sus pasos, en orden</translation>
    </message>
    <message>
        <source>Move &amp;up</source>
        <translation>Mover a&amp;rriba</translation>
    </message>
    <message>
        <source>Move &amp;down</source>
        <translation>Mover a&amp;bajo</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>Q&amp;uitar</translation>
    </message>
    <message>
        <source>Forget the step that is selected</source>
        <translation>Olvidar el paso seleccionado</translation>
    </message>
    <message>
        <source>I &amp;can:</source>
        <translation>&amp;Puedo:</translation>
    </message>
    <message>
        <source>Details:</source>
        <translation>Detalles:</translation>
    </message>
    <message>
        <source>Your steps, in the &amp;order I will do them:</source>
        <translation>Sus pasos, en el &amp;orden en que los haré:</translation>
    </message>
    <message>
        <source>I will do everything you taught me as “%1”.</source>
        <translation>Haré todo lo que me enseñó como «%1».</translation>
    </message>
    <message>
        <source>I cannot go there. Please choose one of the places in the list.</source>
        <translation>No puedo ir allí. Elija uno de los lugares de la lista, por favor.</translation>
    </message>
    <message>
        <source>I cannot reach the %1 from where I am: the way is blocked. Please choose another place.</source>
        <translation>No puedo llegar a %1 desde donde estoy: el camino está bloqueado. Elija otro lugar, por favor.</translation>
    </message>
    <message>
        <source>First pick one of the things I can do, on the left.</source>
        <translation>Primero elija, a la izquierda, una de las cosas que sé hacer.</translation>
    </message>
    <message>
        <source>Please choose where I should go.</source>
        <translation>Elija adónde debo ir, por favor.</translation>
    </message>
    <message>
        <source>Please type the words I should say.</source>
        <translation>Escriba las palabras que debo decir, por favor.</translation>
    </message>
    <message>
        <source>That is not a place I can go to. Please click nearer to a place (a chair, the sofa, a doorway) or choose one from the list.</source>
        <translation>Ese no es un lugar al que yo pueda ir. Haga clic más cerca de un lugar (una silla, el sofá, una puerta) o elija uno de la lista.</translation>
    </message>
    <message>
        <source>Teach me at least one thing to do: pick it, fill in the details, then press “Learn it”.</source>
        <translation>Enséñeme al menos una cosa que hacer: elíjala, complete los detalles y pulse «Aprenderlo».</translation>
    </message>
    <message>
        <source>Those words are too long for me to say (%1 letters). Please use at most %2 letters.</source>
        <translation>Esas palabras son demasiado largas para que yo las diga (%1 letras). Use como máximo %2 letras.</translation>
    </message>
    <message>
        <source>The words have a character I cannot say (such as a control character). Please type them again.</source>
        <translation>Las palabras tienen un carácter que no puedo decir (como un carácter de control). Escríbalas de nuevo, por favor.</translation>
    </message>
    <message>
        <source>Chan&amp;ge it</source>
        <translation>Cam&amp;biarlo</translation>
    </message>
    <message>
        <source>Put the details above in the place of the step that is selected</source>
        <translation>Poner los detalles de arriba en lugar del paso elegido</translation>
    </message>
    <message>
        <source>First choose the step to change in the list below.</source>
        <translation>Elija primero en la lista de abajo el paso que quiere cambiar.</translation>
    </message>
    <message>
        <source>Please choose which thing I should fetch or carry.</source>
        <translation>Elija qué cosa debo traer o llevar.</translation>
    </message>
    <message>
        <source>Please choose where I should take it.</source>
        <translation>Elija a dónde debo llevarlo.</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhenPage</name>
    <message>
        <source>seconds</source>
        <translation>segundos</translation>
    </message>
    <message>
        <source>minutes</source>
        <translation>minutos</translation>
    </message>
    <message>
        <source>hours</source>
        <translation>horas</translation>
    </message>
    <message>
        <source>When should I do it?</source>
        <translation>¿Cuándo debo hacerlo?</translation>
    </message>
    <message>
        <source>Choose what should make me do it, fill in the details and press “Learn it”. If you teach me several things, I wait until they are all so.</source>
        <translation>Elija qué me hará hacerlo, complete los detalles y pulse «Aprenderlo». Si me enseña varias cosas, espero hasta que se cumplan todas.</translation>
    </message>
    <message>
        <source>When something &amp;happens in the house</source>
        <translation>Cuando algo &amp;pasa en la casa</translation>
    </message>
    <message>
        <source>A door opens, the TV is on, the doorbell rings …</source>
        <translation>Se abre una puerta, la tele está encendida, suena el timbre …</translation>
    </message>
    <message>
        <source>When I am &amp;doing something</source>
        <translation>Cuando estoy haciendo al&amp;go</translation>
    </message>
    <message>
        <source>Something you have shown me in “Show Me”, like preparing food</source>
        <translation>Algo que me ha mostrado en «Muéstreme», como preparar la comida</translation>
    </message>
    <message>
        <source>When you or I are in a &amp;place</source>
        <translation>Cuando usted o yo estamos en un &amp;lugar</translation>
    </message>
    <message>
        <source>Where you are, or where I am</source>
        <translation>Donde está usted, o donde estoy yo</translation>
    </message>
    <message>
        <source>At a &amp;time or on a day</source>
        <translation>A una &amp;hora o en un día</translation>
    </message>
    <message>
        <source>Like a diary: a time, some days, or a part of the day</source>
        <translation>Como una agenda: una hora, algunos días o una parte del día</translation>
    </message>
    <message>
        <source>&amp;Only when I tell you</source>
        <translation>Solo cuando yo lo pi&amp;da</translation>
    </message>
    <message>
        <source>I learn it as a new skill and do it when you ask, or as part of something else you teach me</source>
        <translation>Lo aprendo como una habilidad nueva y lo hago cuando usted me lo pida, o como parte de otra cosa que me enseñe</translation>
    </message>
    <message>
        <source>I will not do it by myself. I will keep it in my list of things I can do, so you can use it in other things you teach me, and you can ask me to do it with “Test it” in the main window.</source>
        <translation>No lo haré por mi cuenta. Lo guardaré en mi lista de cosas que sé hacer, para que pueda usarlo en otras cosas que me enseñe, y puede pedirme que lo haga con «Probarlo ahora» en la ventana principal.</translation>
    </message>
    <message>
        <source>Tick this when either this or the condition above should be enough</source>
        <translation>Marque esto cuando baste con esta condición o con la de arriba</translation>
    </message>
    <message>
        <source>&amp;Learn it</source>
        <translation>&amp;Aprenderlo</translation>
    </message>
    <message>
        <source>Put this condition into my memory</source>
        <translation>Guardar esta condición en mi memoria</translation>
    </message>
    <message>
        <source>When I will do it</source>
        <translation>Cuándo lo haré</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>Q&amp;uitar</translation>
    </message>
    <message>
        <source>Forget the condition that is selected</source>
        <translation>Olvidar la condición seleccionada</translation>
    </message>
    <message>
        <source>I will do it &amp;when:</source>
        <translation>Lo haré &amp;cuando:</translation>
    </message>
    <message>
        <source>How long? Please give a time longer than nothing.</source>
        <translation>¿Cuánto tiempo? Indique un tiempo mayor que cero, por favor.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet. Remove the others first, or teach it separately.</source>
        <translation>Un recordatorio a una hora del día todavía no se puede combinar con otras condiciones. Quite primero las otras, o enséñemelo aparte.</translation>
    </message>
    <message>
        <source>A reminder at a time of day cannot be combined with other conditions yet.</source>
        <translation>Un recordatorio a una hora del día todavía no se puede combinar con otras condiciones.</translation>
    </message>
    <message>
        <source>That is not one of the places I know. Please click nearer to a place or choose one from the list.</source>
        <translation>Ese no es uno de los lugares que conozco. Haga clic más cerca de un lugar o elija uno de la lista.</translation>
    </message>
    <message>
        <source>Tell me when I should do it: choose, fill in the details and press “Learn it”. Or choose “Only when I tell you”.</source>
        <translation>Dígame cuándo debo hacerlo: elija, complete los detalles y pulse «Aprenderlo». O elija «Solo cuando yo lo pida».</translation>
    </message>
    <message>
        <source>First choose the condition to change in the list below.</source>
        <translation>Elija primero en la lista de abajo la condición que quiere cambiar.</translation>
    </message>
    <message>
        <source>Chan&amp;ge it</source>
        <translation>Cam&amp;biarlo</translation>
    </message>
    <message>
        <source>Put the details above in the place of the condition that is selected</source>
        <translation>Poner los detalles de arriba en lugar de la condición elegida</translation>
    </message>
    <message>
        <source>O&amp;r: another way it can be</source>
        <translation>&amp;O bien: otra forma posible</translation>
    </message>
</context>
<context>
    <name>ts::gui::WhyDialog</name>
    <message>
        <source>Why didn&apos;t it do it?</source>
        <translation>¿Por qué no lo hizo?</translation>
    </message>
    <message>
        <source>&amp;Behaviour:</source>
        <translation>&amp;Comportamiento:</translation>
    </message>
    <message>
        <source>&amp;At:</source>
        <translation>&amp;A las:</translation>
    </message>
    <message>
        <source>What it waits for, as it was then:</source>
        <translation>Lo que espera, como estaba entonces:</translation>
    </message>
    <message>
        <source>Its conditions, met or not</source>
        <translation>Sus condiciones, cumplidas o no</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Cerrar</translation>
    </message>
    <message>
        <source>I have not been taught anything yet, so there is nothing to explain.</source>
        <translation>Todavía no me han enseñado nada, así que no hay nada que explicar.</translation>
    </message>
    <message>
        <source>✓ yes: %1</source>
        <translation>✓ sí: %1</translation>
    </message>
    <message>
        <source>✗ no: %1</source>
        <translation>✗ no: %1</translation>
    </message>
    <message>
        <source>met: %1</source>
        <translation>cumplida: %1</translation>
    </message>
    <message>
        <source>not met: %1</source>
        <translation>no cumplida: %1</translation>
    </message>
    <message>
        <source>It waits for nothing: it may run at any time.</source>
        <translation>No espera nada: puede funcionar en cualquier momento.</translation>
    </message>
</context>
<context>
    <name>ts::gui::style</name>
    <message>
        <source> minute</source>
        <translation> minuto</translation>
    </message>
    <message>
        <source> minutes</source>
        <translation> minutos</translation>
    </message>
</context>
</TS>
