/** Small hand-written files shared by several tests. */
import { pdbAtom } from './helpers.ts';

// ---- mmCIF
export const HEADER = `data_TEST
#
_entry.id TEST
_struct.title
;A multi-line title with 'quotes'
and a second line; not closing
;
_cell.length_a 40.960(5)
_cell.length_b 18.650
_cell.length_c 22.520
_cell.angle_alpha 90.00
_cell.angle_beta 90.77
_cell.angle_gamma 90.00
_symmetry.space_group_name_H-M 'P 1 21 1'
`;

// Columns deliberately in an unusual order, some optional ones missing (no auth_comp_id,
// no auth_atom_id), quoted atom names with primes.
export const ATOMS = `loop_
_atom_site.group_PDB
_atom_site.id
_atom_site.Cartn_x
_atom_site.Cartn_y
_atom_site.Cartn_z
_atom_site.type_symbol
_atom_site.label_atom_id
_atom_site.label_alt_id
_atom_site.label_comp_id
_atom_site.label_asym_id
_atom_site.auth_asym_id
_atom_site.label_seq_id
_atom_site.auth_seq_id
_atom_site.pdbx_PDB_ins_code
_atom_site.occupancy
_atom_site.B_iso_or_equiv
_atom_site.pdbx_PDB_model_num
ATOM   1  1.000 2.000 3.000 N  N     . MET A A 1 1 ? 1.00 10.0 1
ATOM   2  2.000 2.000 3.000 C  CA    A MET A A 1 1 ? 0.50 11.0 1
ATOM   3  2.100 2.000 3.000 C  CA    B MET A A 1 1 ? 0.50 12.0 1
ATOM   4  3.000 2.000 3.000 C  "C5'" . DA  B B 1 5 A 1.00 13.0 1
HETATM 5  4.000 2.000 3.000 ZN ZN    . ZN  C A . 101 ? 1.00 14.0 1
HETATM 6  5.000 2.000 3.000 O  O     . HOH D A . 201 ? 1.00 15.0 1
ATOM   7  9.000 9.000 9.000 N  N     . MET A A 1 1 ? 1.00 10.0 2
ATOM   8  9.000 9.000 9.000 C  CA    . MET A A 1 1 ? 1.00 10.0 2
#
`;

export const ASSEMBLY = `loop_
_pdbx_struct_assembly.id
_pdbx_struct_assembly.details
1 author_defined_assembly
2 'software_defined_assembly'
#
loop_
_pdbx_struct_assembly_gen.assembly_id
_pdbx_struct_assembly_gen.oper_expression
_pdbx_struct_assembly_gen.asym_id_list
1 '(1-3)'     A,C
1 'P'         B
2 '(1,2)(4,5)' A
#
loop_
_pdbx_struct_oper_list.id
_pdbx_struct_oper_list.type
_pdbx_struct_oper_list.matrix[1][1]
_pdbx_struct_oper_list.matrix[1][2]
_pdbx_struct_oper_list.matrix[1][3]
_pdbx_struct_oper_list.vector[1]
_pdbx_struct_oper_list.matrix[2][1]
_pdbx_struct_oper_list.matrix[2][2]
_pdbx_struct_oper_list.matrix[2][3]
_pdbx_struct_oper_list.vector[2]
_pdbx_struct_oper_list.matrix[3][1]
_pdbx_struct_oper_list.matrix[3][2]
_pdbx_struct_oper_list.matrix[3][3]
_pdbx_struct_oper_list.vector[3]
1 'identity operation' 1 0 0 0  0 1 0 0  0 0 1 0
2 'point symmetry operation' 0 -1 0 0  1 0 0 0  0 0 1 0
3 'point symmetry operation' -1 0 0 0  0 -1 0 0  0 0 1 0
P 'transform to point frame' 1 0 0 10  0 1 0 20  0 0 1 30
4 'translation' 1 0 0 100 0 1 0 0 0 0 1 0
5 'translation' 1 0 0 0 0 1 0 200 0 0 1 0
#
`;

export const FILE = HEADER + ATOMS + ASSEMBLY;


// ---- PDB
const remark = (t: string): string => `REMARK 350 ${t}`.padEnd(80);
export const PDB_FILE = [
  'HEADER    TEST FIXTURE',
  'CRYST1   58.290   86.259   46.299  90.00  90.00  90.00 P 21 21 2     8          ',
  remark('BIOMOLECULE: 1'),
  remark('APPLY THE FOLLOWING TO CHAINS: A,'),
  remark('                   AND CHAINS: B'),
  remark('  BIOMT1   1  1.000000  0.000000  0.000000        0.00000'),
  remark('  BIOMT2   1  0.000000  1.000000  0.000000        0.00000'),
  remark('  BIOMT3   1  0.000000  0.000000  1.000000        0.00000'),
  remark('  BIOMT1   2 -1.000000  0.000000  0.000000       10.00000'),
  remark('  BIOMT2   2  0.000000 -1.000000  0.000000        0.00000'),
  remark('  BIOMT3   2  0.000000  0.000000  1.000000        0.00000'),
  'MODEL        1',
  pdbAtom({ serial: 1, name: ' N  ', res: 'SER', seq: 1, x: 1.5, y: -2.25, z: 3.125, element: 'N' }),
  pdbAtom({ serial: 2, name: ' CA ', alt: 'A', res: 'SER', seq: 1, x: 2, y: 3, z: 4, occ: 0.5, element: 'C' }),
  pdbAtom({ serial: 3, name: ' CA ', alt: 'B', res: 'SER', seq: 1, x: 2.1, y: 3, z: 4, occ: 0.5, element: 'C' }),
  pdbAtom({ serial: 'A0000', name: ' OG ', res: 'SER', seq: 1, ins: 'A', x: 3, y: 3, z: 4 }),
  pdbAtom({ het: true, serial: 5, name: 'ZN  ', res: 'ZN', chain: 'B', seq: 101, x: 5, y: 6, z: 7, element: 'ZN' }),
  'ENDMDL',
  'MODEL        2',
  pdbAtom({ serial: 1, name: ' N  ', res: 'SER', seq: 1, x: 9, y: 9, z: 9, element: 'N' }),
  'ENDMDL',
  'END',
  '',
].join('\n');

// ---- GRO
export const GRO_FILE = [
  'fixture t= 0.0',
  '    3',
  '    1ALA      N    1   0.100   0.200   0.300  0.1000 -0.2000  0.3000',
  '    1ALA     CA    2   0.150   0.200   0.300',
  '    2SOL     OW    3   1.000   1.000   1.000',
  '   3.00000   4.00000   5.00000',
  'fixture t= 1.0',
  '    3',
  '    1ALA      N    1   0.110   0.200   0.300',
  '    1ALA     CA    2   0.160   0.200   0.300',
  '    2SOL     OW    3   1.010   1.000   1.000',
  '   3.00000   4.00000   5.00000',
  '',
].join('\n');
