-- MySQL dump 10.13 (a small one for the tests)
/*!40101 SET NAMES utf8 */;
# a hash comment
DROP TABLE IF EXISTS `Sequences`;
CREATE TABLE `Sequences` (
  `name` varchar(100) NOT NULL COMMENT 'Name, of Sequence',
  `priority` int(10) unsigned NOT NULL,
  `interruptable` tinyint(1) unsigned NOT NULL,
  `schedulable` tinyint(1) unsigned NOT NULL,
  `scenario` varchar(20) NOT NULL,
  `scenarioDescription` varchar(200) NOT NULL,
  `experimentalLocationId` int(11) NOT NULL,
  PRIMARY KEY (`name`,`experimentalLocationId`)
) ENGINE=MyISAM DEFAULT CHARSET=latin1;
LOCK TABLES `Sequences` WRITE;
/*!40000 ALTER TABLE `Sequences` DISABLE KEYS */;
INSERT INTO `Sequences` VALUES ('kettleCheck',50,1,1,'user','It\'s the kettle; café time',1),('lowerTray',10,0,0,'Low Level','Lower the tray if it''s empty',1);
/*!40000 ALTER TABLE `Sequences` ENABLE KEYS */;
UNLOCK TABLES;
CREATE TABLE `ActionRules` (
  `name` varchar(100) NOT NULL,
  `ruleOrder` int(11) NOT NULL,
  `ruleType` char(1) NOT NULL,
  `notConnector` tinyint(1) NOT NULL,
  `andOrConnector` tinyint(4) NOT NULL,
  `ruleActionText` varchar(150) NOT NULL,
  `rule` varchar(500) NOT NULL,
  `action` varchar(150) NOT NULL,
  `ExperimentalLocationId` int(11) NOT NULL DEFAULT '1',
  PRIMARY KEY (`name`,`ruleOrder`,`ExperimentalLocationId`) USING BTREE
);
INSERT INTO `ActionRules` VALUES ('kettleCheck',1,'A',0,0,'says \'Tea?\'','','speak,0,Tea; or coffee?,,wait',1),('kettleCheck',0,'R',0,0,'Kettle on for 2 min','SELECT * FROM Sensors WHERE sensorId = 51 AND value > 0 and lastUpdate+INTERVAL 120 SECOND <= NOW()','',1),
('lowerTray',0,'A',0,0,'tray\\down\nnow','','tray,0,down,,wait',1);
CREATE TABLE `Sensors` (`sensorId` int(11) NOT NULL, `value` text NOT NULL, `locationId` int(11) NOT NULL, `name` text NOT NULL, `sensorTypeId` int(11) NOT NULL, `icon` int(11) DEFAULT NULL);
INSERT INTO `Sensors` (`sensorId`,`name`,`value`,`locationId`,`sensorTypeId`,`icon`) VALUES (51,'Kettle','0',10,4,NULL),(700,'a1','false',0,6,3);
