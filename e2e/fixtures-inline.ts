/** Tiny hand-written structures the e2e tests upload or serve from the loopback mirror. */

export const MIRROR_ID = '9ZZZ';

/** A six-atom mmCIF (two residues of chain A) with a two-operator assembly, served as 9ZZZ.cif by the loopback mirror. */
export const MIRROR_CIF = `data_9ZZZ
#
_cell.length_a 40.000
_cell.length_b 40.000
_cell.length_c 40.000
_cell.angle_alpha 90.00
_cell.angle_beta 90.00
_cell.angle_gamma 90.00
#
loop_
_atom_site.group_PDB
_atom_site.id
_atom_site.type_symbol
_atom_site.label_atom_id
_atom_site.label_alt_id
_atom_site.label_comp_id
_atom_site.label_asym_id
_atom_site.label_entity_id
_atom_site.label_seq_id
_atom_site.pdbx_PDB_ins_code
_atom_site.Cartn_x
_atom_site.Cartn_y
_atom_site.Cartn_z
_atom_site.occupancy
_atom_site.B_iso_or_equiv
_atom_site.auth_seq_id
_atom_site.auth_asym_id
_atom_site.pdbx_PDB_model_num
ATOM 1 N N . GLY A 1 1 ? 0.000 0.000 0.000 1.00 10.00 1 A 1
ATOM 2 C CA . GLY A 1 1 ? 1.458 0.000 0.000 1.00 11.00 1 A 1
ATOM 3 C C . GLY A 1 1 ? 2.009 1.420 0.000 1.00 12.00 1 A 1
ATOM 4 O O . GLY A 1 1 ? 1.251 2.390 0.000 1.00 13.00 1 A 1
ATOM 5 N N . SER A 1 2 ? 3.332 1.536 0.000 1.00 14.00 2 A 1
ATOM 6 O OG . SER A 1 2 ? 4.100 2.800 0.500 1.00 15.00 2 A 1
#
loop_
_pdbx_struct_assembly.id
_pdbx_struct_assembly.details
1 author_defined_assembly
#
_pdbx_struct_assembly_gen.assembly_id 1
_pdbx_struct_assembly_gen.oper_expression '(1-2)'
_pdbx_struct_assembly_gen.asym_id_list A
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
1 'identity operation' 1 0 0 0 0 1 0 0 0 0 1 0
2 'point symmetry operation' -1 0 0 0 0 -1 0 0 0 0 1 0
#
`;

function atom(serial: number, name: string, res: string, chain: string, seq: number, x: number, y: number, z: number, el: string): string {
  const n = name.length < 4 ? ` ${name.padEnd(3)}` : name;
  return 'ATOM  ' + String(serial).padStart(5) + ' ' + n + ' ' + res.padStart(3) + ' ' + chain + String(seq).padStart(4) +
    '    ' + x.toFixed(3).padStart(8) + y.toFixed(3).padStart(8) + z.toFixed(3).padStart(8) + '  1.00 20.00          ' + el.padStart(2);
}

/** Two carbon atoms (van der Waals radius 1.7 Å) 2.0 Å apart on the x axis, in chains A and B so colour-by-chain tells them apart: their spheres intersect in a circle of radius sqrt(1.7² − 1²). */
export const TWO_SPHERES_PDB = [
  atom(1, 'C1', 'TWO', 'A', 1, -1.0, 0, 0, 'C'),
  atom(2, 'C2', 'TWO', 'B', 1, 1.0, 0, 0, 'C'),
  'END',
].join('\n') + '\n';

/** A PDB file whose third ATOM record has a non-numeric y coordinate (line 3). */
export const MALFORMED_PDB = [
  atom(1, 'N', 'GLY', 'A', 1, 0, 0, 0, 'N'),
  atom(2, 'CA', 'GLY', 'A', 1, 1.458, 0, 0, 'C'),
  atom(3, 'C', 'GLY', 'A', 1, 2.009, 1.42, 0, 'C').replace('   1.420', '   1.4x0'),
  'END',
].join('\n') + '\n';
